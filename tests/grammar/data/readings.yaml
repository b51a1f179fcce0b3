# Expected English readings (``hltl explain``) of every bundled spec and of the bundled study's
# formulas, checked by tests/grammar/test_english.py.  Each was read against its formula by hand:
# a reading must say what the formula means, no more and no less (finite traces: "then or later"
# includes the same instant; "until B, which must come" is the strong U).
samples:
  example1:
    phi1_1: At some point (*phi2_1* is done, (then or later *phi2_2* is done) and then or later *phi2_3*
      is done).
    phi2_1: Reach s_a, then (or at the same time) t_a.
    phi2_2: Reach s_b, then (or at the same time) t_b.
    phi2_3: Reach s_c, then (or at the same time) t_c.
  example1_fine:
    phi1_1: Do *phi2_1*, then (or at the same time) *phi2_2*.
    phi2_1: Reach s_a, then (or at the same time) t_a.
    phi2_2: Do *phi3_1* and *phi3_2*, in any order.
    phi3_1: Reach s_b, then (or at the same time) t_b.
    phi3_2: Reach s_c, then (or at the same time) t_c.
  example1_standard:
    phi: At some point (s_a and (then or later (t_a, (reach s_b, then (or at the same time) t_b) and (reach
      s_c, then (or at the same time) t_c)))).
  expressiveness:
    phi1_1: Do *phi2_1* and *phi2_2*, in any order.
    phi2_1: Not b until (a and not b), which must come.
    phi2_2: Not a until (b and not a), which must come.
  flat1:
    phi1_1: At some point (at d5, doing default and (at the next instant ((doing carrybin until doing
      dispose, which must come) and then or later doing default))). Never visit public while doing carrybin.
      At some point (at g, (at the next instant (at g and doing emptybin)) and then or later (at d5 and
      at the next instant (at d5 and doing default))).
  flat12:
    phi1_1: 'At some point (at d5, doing default and (at the next instant ((doing carrybin until doing
      dispose, which must come) and then or later doing default))). Never visit public while doing carrybin.
      At some point (at g, (at the next instant (at g and doing emptybin)) and then or later (at d5 and
      at the next instant (at d5 and doing default))). Deliver from p to d10 with carry: from some visit
      to p, carry holds until d10 is reached, and not at the instant right after. Deliver from p to d7
      with carry: from some visit to p, carry holds until d7 is reached, and not at the instant right
      after. Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and
      not at the instant right after. Never visit public while doing carry.'
  flat123:
    phi1_1: 'At some point (at d5, doing default and (at the next instant ((doing carrybin until doing
      dispose, which must come) and then or later doing default))). Never visit public while doing carrybin.
      At some point (at g, (at the next instant (at g and doing emptybin)) and then or later (at d5 and
      at the next instant (at d5 and doing default))). Deliver from p to d10 with carry: from some visit
      to p, carry holds until d10 is reached, and not at the instant right after. Deliver from p to d7
      with carry: from some visit to p, carry holds until d7 is reached, and not at the instant right
      after. Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and
      not at the instant right after. Take a photo at m1: at some point, doing photo while at m1. Take
      a photo at m4: at some point, doing photo while at m4. Take a photo at m6: at some point, doing
      photo while at m6. Always (if (at none of m1, m2, m3, m4, m5 and m6), then not doing camera). Deliver
      from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached, and not at the
      instant right after. Never visit public while doing carry. Guide from d11 to m6: from some visit
      to d11, guide holds until m6 is reached, and not at the instant right after.'
  flat13:
    phi1_1: 'At some point (at d5, doing default and (at the next instant ((doing carrybin until doing
      dispose, which must come) and then or later doing default))). Never visit public while doing carrybin.
      At some point (at g, (at the next instant (at g and doing emptybin)) and then or later (at d5 and
      at the next instant (at d5 and doing default))). Take a photo at m1: at some point, doing photo
      while at m1. Take a photo at m4: at some point, doing photo while at m4. Take a photo at m6: at
      some point, doing photo while at m6. Always (if (at none of m1, m2, m3, m4, m5 and m6), then not
      doing camera). Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is
      reached, and not at the instant right after. Never visit public while doing carry. Guide from d11
      to m6: from some visit to d11, guide holds until m6 is reached, and not at the instant right after.'
  flat2:
    phi1_1: 'Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached,
      and not at the instant right after. Deliver from p to d7 with carry: from some visit to p, carry
      holds until d7 is reached, and not at the instant right after. Deliver from p to d5 with carry:
      from some visit to p, carry holds until d5 is reached, and not at the instant right after. Never
      visit public while doing carry.'
  flat23:
    phi1_1: 'Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached,
      and not at the instant right after. Deliver from p to d7 with carry: from some visit to p, carry
      holds until d7 is reached, and not at the instant right after. Deliver from p to d5 with carry:
      from some visit to p, carry holds until d5 is reached, and not at the instant right after. Take
      a photo at m1: at some point, doing photo while at m1. Take a photo at m4: at some point, doing
      photo while at m4. Take a photo at m6: at some point, doing photo while at m6. Always (if (at none
      of m1, m2, m3, m4, m5 and m6), then not doing camera). Deliver from d5 to d3 with carry: from some
      visit to d5, carry holds until d3 is reached, and not at the instant right after. Never visit public
      while doing carry. Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached,
      and not at the instant right after.'
  flat3:
    phi1_1: 'Take a photo at m1: at some point, doing photo while at m1. Take a photo at m4: at some point,
      doing photo while at m4. Take a photo at m6: at some point, doing photo while at m6. Always (if
      (at none of m1, m2, m3, m4, m5 and m6), then not doing camera). Deliver from d5 to d3 with carry:
      from some visit to d5, carry holds until d3 is reached, and not at the instant right after. Never
      visit public while doing carry. Guide from d11 to m6: from some visit to d11, guide holds until
      m6 is reached, and not at the instant right after.'
  scenario1:
    phi1_1: Do *phi2_1* and *phi2_2*, in any order.
    phi2_1: At some point (at d5, doing default and (at the next instant ((doing carrybin until doing
      dispose, which must come) and then or later doing default))). Never visit public while doing carrybin.
    phi2_2: At some point (at g, (at the next instant (at g and doing emptybin)) and then or later (at
      d5 and at the next instant (at d5 and doing default))).
  scenario12:
    phi1_1: Do *phi2_1* and *phi2_2*, in any order.
    phi2_1: Do *phi3_1* and *phi3_2*, in any order.
    phi3_1: At some point (at d5, doing default and (at the next instant ((doing carrybin until doing
      dispose, which must come) and then or later doing default))). Never visit public while doing carrybin.
    phi3_2: At some point (at g, (at the next instant (at g and doing emptybin)) and then or later (at
      d5 and at the next instant (at d5 and doing default))).
    phi2_2: Do *phi3_3*, *phi3_4* and *phi3_5*, in any order.
    phi3_3: 'Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi3_4: 'Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and
      not at the instant right after. Never visit public while doing carry.'
    phi3_5: 'Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and
      not at the instant right after. Never visit public while doing carry.'
  scenario123:
    phi1_1: Do *phi2_1*, *phi2_2* and *phi2_3*, in any order.
    phi2_1: Do *phi3_1* and *phi3_2*, in any order.
    phi3_1: At some point (at d5, doing default and (at the next instant ((doing carrybin until doing
      dispose, which must come) and then or later doing default))). Never visit public while doing carrybin.
    phi3_2: At some point (at g, (at the next instant (at g and doing emptybin)) and then or later (at
      d5 and at the next instant (at d5 and doing default))).
    phi2_2: Do *phi3_3*, *phi3_4* and *phi3_5*, in any order.
    phi3_3: 'Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi3_4: 'Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and
      not at the instant right after. Never visit public while doing carry.'
    phi3_5: 'Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and
      not at the instant right after. Never visit public while doing carry.'
    phi2_3: Do *phi3_6*, *phi3_7* and *phi3_8*, in any order.
    phi3_6: Do *phi4_1*, *phi4_2* and *phi4_3*, in any order.
    phi4_1: 'Take a photo at m1: at some point, doing photo while at m1. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi4_2: 'Take a photo at m4: at some point, doing photo while at m4. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi4_3: 'Take a photo at m6: at some point, doing photo while at m6. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi3_7: 'Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi3_8: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at
      the instant right after.'
  scenario13:
    phi1_1: Do *phi2_1* and *phi2_2*, in any order.
    phi2_1: Do *phi3_1* and *phi3_2*, in any order.
    phi3_1: At some point (at d5, doing default and (at the next instant ((doing carrybin until doing
      dispose, which must come) and then or later doing default))). Never visit public while doing carrybin.
    phi3_2: At some point (at g, (at the next instant (at g and doing emptybin)) and then or later (at
      d5 and at the next instant (at d5 and doing default))).
    phi2_2: Do *phi3_3*, *phi3_4* and *phi3_5*, in any order.
    phi3_3: Do *phi4_1*, *phi4_2* and *phi4_3*, in any order.
    phi4_1: 'Take a photo at m1: at some point, doing photo while at m1. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi4_2: 'Take a photo at m4: at some point, doing photo while at m4. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi4_3: 'Take a photo at m6: at some point, doing photo while at m6. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi3_4: 'Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi3_5: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at
      the instant right after.'
  scenario1_seq:
    phi1_1: Do *phi2_1*, then (or at the same time) *phi2_2*.
    phi2_1: At some point (at d5, doing default and (at the next instant ((doing carrybin until doing
      dispose, which must come) and then or later doing default))). Never visit public while doing carrybin.
    phi2_2: At some point (at g, (at the next instant (at g and doing emptybin)) and then or later (at
      d5 and at the next instant (at d5 and doing default))).
  scenario1or2and3:
    phi1_1: At some point *phi2_1* or *phi2_2* is done. Do *phi2_3*.
    phi2_1: Do *phi3_1* and *phi3_2*, in any order.
    phi3_1: At some point (at d5, doing default and (at the next instant ((doing carrybin until doing
      dispose, which must come) and then or later doing default))). Never visit public while doing carrybin.
    phi3_2: At some point (at g, (at the next instant (at g and doing emptybin)) and then or later (at
      d5 and at the next instant (at d5 and doing default))).
    phi2_2: Do *phi3_3*, *phi3_4* and *phi3_5*, in any order.
    phi3_3: 'Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi3_4: 'Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and
      not at the instant right after. Never visit public while doing carry.'
    phi3_5: 'Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and
      not at the instant right after. Never visit public while doing carry.'
    phi2_3: Do *phi3_6*, *phi3_7* and *phi3_8*, in any order.
    phi3_6: Do *phi4_1*, *phi4_2* and *phi4_3*, in any order.
    phi4_1: 'Take a photo at m1: at some point, doing photo while at m1. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi4_2: 'Take a photo at m4: at some point, doing photo while at m4. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi4_3: 'Take a photo at m6: at some point, doing photo while at m6. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi3_7: 'Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi3_8: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at
      the instant right after.'
  scenario1or2or3:
    phi1_1: At some point (at least one of *phi2_1*, *phi2_2* and *phi2_3* is done).
    phi2_1: Do *phi3_1* and *phi3_2*, in any order.
    phi3_1: At some point (at d5, doing default and (at the next instant ((doing carrybin until doing
      dispose, which must come) and then or later doing default))). Never visit public while doing carrybin.
    phi3_2: At some point (at g, (at the next instant (at g and doing emptybin)) and then or later (at
      d5 and at the next instant (at d5 and doing default))).
    phi2_2: Do *phi3_3*, *phi3_4* and *phi3_5*, in any order.
    phi3_3: 'Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi3_4: 'Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and
      not at the instant right after. Never visit public while doing carry.'
    phi3_5: 'Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and
      not at the instant right after. Never visit public while doing carry.'
    phi2_3: Do *phi3_6*, *phi3_7* and *phi3_8*, in any order.
    phi3_6: Do *phi4_1*, *phi4_2* and *phi4_3*, in any order.
    phi4_1: 'Take a photo at m1: at some point, doing photo while at m1. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi4_2: 'Take a photo at m4: at some point, doing photo while at m4. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi4_3: 'Take a photo at m6: at some point, doing photo while at m6. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi3_7: 'Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi3_8: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at
      the instant right after.'
  scenario2:
    phi1_1: Do *phi2_1*, *phi2_2* and *phi2_3*, in any order.
    phi2_1: 'Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi2_2: 'Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and
      not at the instant right after. Never visit public while doing carry.'
    phi2_3: 'Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and
      not at the instant right after. Never visit public while doing carry.'
  scenario23:
    phi1_1: Do *phi2_1* and *phi2_2*, in any order.
    phi2_1: Do *phi3_1*, *phi3_2* and *phi3_3*, in any order.
    phi3_1: 'Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi3_2: 'Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and
      not at the instant right after. Never visit public while doing carry.'
    phi3_3: 'Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and
      not at the instant right after. Never visit public while doing carry.'
    phi2_2: Do *phi3_4*, *phi3_5* and *phi3_6*, in any order.
    phi3_4: Do *phi4_1*, *phi4_2* and *phi4_3*, in any order.
    phi4_1: 'Take a photo at m1: at some point, doing photo while at m1. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi4_2: 'Take a photo at m4: at some point, doing photo while at m4. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi4_3: 'Take a photo at m6: at some point, doing photo while at m6. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi3_5: 'Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi3_6: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at
      the instant right after.'
  scenario2_seq:
    phi1_1: Do *phi2_1*, then *phi2_2*, then *phi2_3* (each at the same time as the one before it, or
      later).
    phi2_1: 'Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi2_2: 'Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and
      not at the instant right after. Never visit public while doing carry.'
    phi2_3: 'Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and
      not at the instant right after. Never visit public while doing carry.'
  scenario3:
    phi1_1: Do *phi2_1*, *phi2_2* and *phi2_3*, in any order.
    phi2_1: Do *phi3_1*, *phi3_2* and *phi3_3*, in any order.
    phi3_1: 'Take a photo at m1: at some point, doing photo while at m1. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi3_2: 'Take a photo at m4: at some point, doing photo while at m4. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi3_3: 'Take a photo at m6: at some point, doing photo while at m6. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi2_2: 'Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi2_3: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at
      the instant right after.'
  scenario3_seq:
    phi1_1: Do *phi2_1*, then *phi2_2*, then *phi2_3* (each at the same time as the one before it, or
      later).
    phi2_1: Do *phi3_1*, then *phi3_2*, then *phi3_3* (each at the same time as the one before it, or
      later).
    phi3_1: 'Take a photo at m1: at some point, doing photo while at m1. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi3_2: 'Take a photo at m4: at some point, doing photo while at m4. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi3_3: 'Take a photo at m6: at some point, doing photo while at m6. Always (if (at none of m1, m2,
      m3, m4, m5 and m6), then not doing camera).'
    phi2_2: 'Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached,
      and not at the instant right after. Never visit public while doing carry.'
    phi2_3: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at
      the instant right after.'
  study_task4:
    phi1_1: Do *phi2_1*, then (or at the same time) *phi2_2*. Do *phi2_3*, then (or at the same time)
      *phi2_4*.
    phi2_1: Reach s_cc, then (or at the same time) t_cc.
    phi2_2: Reach s_dm, then (or at the same time) t_dm.
    phi2_3: Reach s_st, then (or at the same time) t_st.
    phi2_4: Reach s_ht, then (or at the same time) t_ht.
  study_task4_standard:
    phi: Reach s_cc, then (or at the same time) t_cc. Reach s_dm, then (or at the same time) t_dm. Reach
      s_st, then (or at the same time) t_st. Reach s_ht, then (or at the same time) t_ht. t_cc happens,
      and s_dm does not happen before it. t_st happens, and s_ht does not happen before it.
  study_task5:
    phi1_1: Do *phi2_1*, then *phi2_2*, then *phi2_3* (each at the same time as the one before it, or
      later).
    phi2_1: Reach s_cc, then (or at the same time) t_cc.
    phi2_2: Reach s_dm, then (or at the same time) t_dm. Reach s_st, then (or at the same time) t_st.
    phi2_3: Reach s_ht, then (or at the same time) t_ht.
  study_task5_standard:
    phi: Reach s_cc, then (or at the same time) t_cc. Reach s_dm, then (or at the same time) t_dm. Reach
      s_st, then (or at the same time) t_st. Reach s_ht, then (or at the same time) t_ht. t_cc happens,
      and s_dm does not happen before it. t_cc happens, and s_st does not happen before it. t_dm happens,
      and s_ht does not happen before it. t_st happens, and s_ht does not happen before it.
study:
  task1.standard: Reach s_cc, then (or at the same time) t_cc. Reach s_dm, then (or at the same time)
    t_dm. Reach s_st, then (or at the same time) t_st. t_cc happens, and s_dm does not happen before it.
    t_dm happens, and s_st does not happen before it.
  task1.hierarchical:
    phi1: Do *a*, then *b*, then *c* (each at the same time as the one before it, or later).
    a: Reach s_cc, then (or at the same time) t_cc.
    b: Reach s_dm, then (or at the same time) t_dm.
    c: Reach s_st, then (or at the same time) t_st.
  task2.standard: Either (reach s_cc, then (or at the same time) t_cc) or (reach s_ht, then (or at the
    same time) t_ht). Reach s_st, then (or at the same time) t_st. Not s_st until (either t_cc or t_ht),
    which must come.
  task2.hierarchical:
    phi1: Do *a*, then (or at the same time) *b*.
    a: Either (reach s_cc, then (or at the same time) t_cc) or (reach s_ht, then (or at the same time)
      t_ht).
    b: Reach s_st, then (or at the same time) t_st.
  task3.standard: Reach s_cc, then (or at the same time) t_cc. Reach s_dm, then (or at the same time)
    t_dm. Reach s_st, then (or at the same time) t_st. Reach s_ht, then (or at the same time) t_ht. t_cc
    happens, and s_st does not happen before it. t_dm happens, and s_st does not happen before it. t_cc
    happens, and s_ht does not happen before it. t_dm happens, and s_ht does not happen before it.
  task3.hierarchical:
    phi1: Do *a*, then (or at the same time) *b*.
    a: Reach s_cc, then (or at the same time) t_cc. Reach s_dm, then (or at the same time) t_dm.
    b: Reach s_st, then (or at the same time) t_st. Reach s_ht, then (or at the same time) t_ht.
  task4.standard: Reach s_cc, then (or at the same time) t_cc. Reach s_dm, then (or at the same time)
    t_dm. Reach s_st, then (or at the same time) t_st. Reach s_ht, then (or at the same time) t_ht. t_cc
    happens, and s_dm does not happen before it. t_st happens, and s_ht does not happen before it.
  task4.hierarchical:
    phi1: Do *a* and *b*, in any order.
    a: Do *c*, then (or at the same time) *d*.
    c: Reach s_cc, then (or at the same time) t_cc.
    d: Reach s_dm, then (or at the same time) t_dm.
    b: Do *e*, then (or at the same time) *h*.
    e: Reach s_st, then (or at the same time) t_st.
    h: Reach s_ht, then (or at the same time) t_ht.
  task5.standard: Reach s_cc, then (or at the same time) t_cc. Reach s_dm, then (or at the same time)
    t_dm. Reach s_st, then (or at the same time) t_st. Reach s_ht, then (or at the same time) t_ht. t_cc
    happens, and s_dm does not happen before it. t_cc happens, and s_st does not happen before it. t_dm
    happens, and s_ht does not happen before it. t_st happens, and s_ht does not happen before it.
  task5.hierarchical:
    phi1: Do *a*, then *b*, then *c* (each at the same time as the one before it, or later).
    a: Reach s_cc, then (or at the same time) t_cc.
    b: Reach s_dm, then (or at the same time) t_dm. Reach s_st, then (or at the same time) t_st.
    c: Reach s_ht, then (or at the same time) t_ht.
  task6.standard: Either ((reach s_cc, then (or at the same time) t_cc), (reach s_dm, then (or at the
    same time) t_dm) and (t_cc happens, and s_dm does not happen before it)) or ((reach s_st, then (or
    at the same time) t_st), (reach s_ht, then (or at the same time) t_ht) and (t_st happens, and s_ht
    does not happen before it)).
  task6.hierarchical:
    phi1: Do *a* or *b* (at least one of them).
    a: Do *c*, then (or at the same time) *d*.
    c: Reach s_cc, then (or at the same time) t_cc.
    d: Reach s_dm, then (or at the same time) t_dm.
    b: Do *e*, then (or at the same time) *h*.
    e: Reach s_st, then (or at the same time) t_st.
    h: Reach s_ht, then (or at the same time) t_ht.
  task7.standard: Reach s_cc, then (or at the same time) t_cc. Reach s_dm, then (or at the same time)
    t_dm. Reach s_st, then (or at the same time) t_st. Reach s_ht, then (or at the same time) t_ht. t_dm
    happens, and s_cc does not happen before it. t_st happens, and s_cc does not happen before it. t_ht
    happens, and s_cc does not happen before it.
  task7.hierarchical:
    phi1: Do *a*, then (or at the same time) *b*.
    a: Reach s_dm, then (or at the same time) t_dm. Reach s_st, then (or at the same time) t_st. Reach
      s_ht, then (or at the same time) t_ht.
    b: Reach s_cc, then (or at the same time) t_cc.
  obj1.standard: Reach s_cc, then (or at the same time) t_cc. Reach s_st, then (or at the same
    time) t_st. Reach s_ht, then (or at the same time) t_ht. t_cc happens, and s_st does not happen before
    it. t_st happens, and s_ht does not happen before it.
  obj1.hierarchical:
    phi1: Do *a*, then *b*, then *c* (each at the same time as the one before it, or later).
    a: Reach s_cc, then (or at the same time) t_cc.
    b: Reach s_st, then (or at the same time) t_st.
    c: Reach s_ht, then (or at the same time) t_ht.
  obj2.standard: Reach s_dm, then (or at the same time) t_dm. Reach s_ht, then (or at the same
    time) t_ht. Reach s_cc, then (or at the same time) t_cc. t_dm happens, and s_cc does not happen before
    it. t_ht happens, and s_cc does not happen before it.
  obj2.hierarchical:
    phi1: Do *a*, then (or at the same time) *b*.
    a: Reach s_dm, then (or at the same time) t_dm. Reach s_ht, then (or at the same time) t_ht.
    b: Reach s_cc, then (or at the same time) t_cc.
  obj3.standard: Either (reach s_cc, then (or at the same time) t_cc) or (reach s_dm, then (or
    at the same time) t_dm). Reach s_st, then (or at the same time) t_st. Reach s_ht, then (or at the
    same time) t_ht. Not s_st until (either t_cc or t_dm), which must come. Not s_ht until (either t_cc
    or t_dm), which must come.
  obj3.hierarchical:
    phi1: Do *a*, then (or at the same time) *b*.
    a: Either (reach s_cc, then (or at the same time) t_cc) or (reach s_dm, then (or at the same time)
      t_dm).
    b: Reach s_st, then (or at the same time) t_st. Reach s_ht, then (or at the same time) t_ht.
  obj4.standard: Reach s_dm, then (or at the same time) t_dm. Reach s_cc, then (or at the same
    time) t_cc. Reach s_ht, then (or at the same time) t_ht. Reach s_st, then (or at the same time) t_st.
    t_dm happens, and s_cc does not happen before it. t_dm happens, and s_ht does not happen before it.
    t_cc happens, and s_st does not happen before it. t_ht happens, and s_st does not happen before it.
  obj4.hierarchical:
    phi1: Do *a*, then *b*, then *c* (each at the same time as the one before it, or later).
    a: Reach s_dm, then (or at the same time) t_dm.
    b: Reach s_cc, then (or at the same time) t_cc. Reach s_ht, then (or at the same time) t_ht.
    c: Reach s_st, then (or at the same time) t_st.
  trace1.standard: Reach s_cc, then (or at the same time) t_cc. Reach s_dm, then (or at the same time)
    t_dm. t_cc happens, and s_dm does not happen before it.
  trace2.standard: Reach s_cc, then (or at the same time) t_cc. Reach s_dm, then (or at the same time)
    t_dm. t_cc happens, and s_dm does not happen before it.
  trace3.standard: Either (reach s_st, then (or at the same time) t_st) or (reach s_ht, then (or at the
    same time) t_ht). Never reach s_cc.
