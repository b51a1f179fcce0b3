# Expected English readings (``hltl explain``) of every bundled spec and of the bundled study's
# formulas, checked by tests/grammar/test_english.py.  Each was read against its formula by hand:
# a reading must say what the formula means, no more and no less (finite traces: "at that instant
# or later" includes the instant, "(which must exist)" is the strong X, "if there is one" the weak N,
# "(which must come)" the strong U).  A spec's safety conjunct binds until the spec is done (Alg. 1).
# These two sections were rewritten for issue 22 from the reader's output and reviewed line by line;
# the section at the end was written by hand before that code.
samples:
  example1:
    phi1_1: At some point, phi2_1 is done, and from then on, do phi2_2 and phi2_3, in any order.
    phi2_1: First reach s_a, then t_a (at the same instant or later).
    phi2_2: First reach s_b, then t_b (at the same instant or later).
    phi2_3: First reach s_c, then t_c (at the same instant or later).
  example1_fine:
    phi1_1: First do phi2_1, then phi2_2 (at the same instant or later).
    phi2_1: First reach s_a, then t_a (at the same instant or later).
    phi2_2: Do phi3_1 and phi3_2, in any order.
    phi3_1: First reach s_b, then t_b (at the same instant or later).
    phi3_2: First reach s_c, then t_c (at the same instant or later).
  example1_standard:
    phi: |-
      At some point, s_a holds, and at that instant or later, t_a holds, and from then on:
        - first reach s_b, then t_b (at the same instant or later);
        - first reach s_c, then t_c (at the same instant or later).
  expressiveness:
    phi1_1: Do phi2_1 and phi2_2, in any order.
    phi2_1: b does not hold until an instant where a holds and b does not hold (which must come).
    phi2_2: a does not hold until an instant where b holds and a does not hold (which must come).
  flat1:
    phi1_1: |-
      At some point, at desk d5 and staying idle, and from the next instant (which must exist):
        - carrying the bin until emptying the bin (which must come);
        - stay idle at that instant or later.
      Until this task is done, never visit the public area while carrying the bin.
      At some point, at garbage room g, and:
        - at the next instant (which must exist), at garbage room g and carrying the empty bin;
        - at that instant or later, at desk d5, and at the next instant (which must exist), at desk d5 and staying idle.
  flat12:
    phi1_1: |-
      At some point, at desk d5 and staying idle, and from the next instant (which must exist):
        - carrying the bin until emptying the bin (which must come);
        - stay idle at that instant or later.
      Until this task is done, never visit the public area while carrying the bin.
      At some point, at garbage room g, and:
        - at the next instant (which must exist), at garbage room g and carrying the empty bin;
        - at that instant or later, at desk d5, and at the next instant (which must exist), at desk d5 and staying idle.
      Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached, and not at the instant right after (which must exist).
      Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and not at the instant right after (which must exist).
      Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
  flat123:
    phi1_1: |-
      At some point, at desk d5 and staying idle, and from the next instant (which must exist):
        - carrying the bin until emptying the bin (which must come);
        - stay idle at that instant or later.
      Until this task is done, never visit the public area while carrying the bin.
      At some point, at garbage room g, and:
        - at the next instant (which must exist), at garbage room g and carrying the empty bin;
        - at that instant or later, at desk d5, and at the next instant (which must exist), at desk d5 and staying idle.
      Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached, and not at the instant right after (which must exist).
      Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and not at the instant right after (which must exist).
      Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and not at the instant right after (which must exist).
      Take a photo at m1: at some point, doing photo while at m1.
      Take a photo at m4: at some point, doing photo while at m4.
      Take a photo at m6: at some point, doing photo while at m6.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
      Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
      Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at the instant right after (which must exist).
  flat13:
    phi1_1: |-
      At some point, at desk d5 and staying idle, and from the next instant (which must exist):
        - carrying the bin until emptying the bin (which must come);
        - stay idle at that instant or later.
      Until this task is done, never visit the public area while carrying the bin.
      At some point, at garbage room g, and:
        - at the next instant (which must exist), at garbage room g and carrying the empty bin;
        - at that instant or later, at desk d5, and at the next instant (which must exist), at desk d5 and staying idle.
      Take a photo at m1: at some point, doing photo while at m1.
      Take a photo at m4: at some point, doing photo while at m4.
      Take a photo at m6: at some point, doing photo while at m6.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
      Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
      Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at the instant right after (which must exist).
  flat2:
    phi1_1: |-
      Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached, and not at the instant right after (which must exist).
      Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and not at the instant right after (which must exist).
      Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
  flat23:
    phi1_1: |-
      Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached, and not at the instant right after (which must exist).
      Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and not at the instant right after (which must exist).
      Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and not at the instant right after (which must exist).
      Take a photo at m1: at some point, doing photo while at m1.
      Take a photo at m4: at some point, doing photo while at m4.
      Take a photo at m6: at some point, doing photo while at m6.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
      Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
      Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at the instant right after (which must exist).
  flat3:
    phi1_1: |-
      Take a photo at m1: at some point, doing photo while at m1.
      Take a photo at m4: at some point, doing photo while at m4.
      Take a photo at m6: at some point, doing photo while at m6.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
      Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
      Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at the instant right after (which must exist).
  scenario1:
    phi1_1: Do phi2_1 and phi2_2, in any order.
    phi2_1: |-
      At some point, at desk d5 and staying idle, and from the next instant (which must exist):
        - carrying the bin until emptying the bin (which must come);
        - stay idle at that instant or later.
      Until this task is done, never visit the public area while carrying the bin.
    phi2_2: |-
      At some point, at garbage room g, and:
        - at the next instant (which must exist), at garbage room g and carrying the empty bin;
        - at that instant or later, at desk d5, and at the next instant (which must exist), at desk d5 and staying idle.
  scenario12:
    phi1_1: Do phi2_1 and phi2_2, in any order.
    phi2_1: Do phi3_1 and phi3_2, in any order.
    phi3_1: |-
      At some point, at desk d5 and staying idle, and from the next instant (which must exist):
        - carrying the bin until emptying the bin (which must come);
        - stay idle at that instant or later.
      Until this task is done, never visit the public area while carrying the bin.
    phi3_2: |-
      At some point, at garbage room g, and:
        - at the next instant (which must exist), at garbage room g and carrying the empty bin;
        - at that instant or later, at desk d5, and at the next instant (which must exist), at desk d5 and staying idle.
    phi2_2: Do phi3_3, phi3_4 and phi3_5, in any order.
    phi3_3: |-
      Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_4: |-
      Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_5: |-
      Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
  scenario123:
    phi1_1: Do phi2_1, phi2_2 and phi2_3, in any order.
    phi2_1: Do phi3_1 and phi3_2, in any order.
    phi3_1: |-
      At some point, at desk d5 and staying idle, and from the next instant (which must exist):
        - carrying the bin until emptying the bin (which must come);
        - stay idle at that instant or later.
      Until this task is done, never visit the public area while carrying the bin.
    phi3_2: |-
      At some point, at garbage room g, and:
        - at the next instant (which must exist), at garbage room g and carrying the empty bin;
        - at that instant or later, at desk d5, and at the next instant (which must exist), at desk d5 and staying idle.
    phi2_2: Do phi3_3, phi3_4 and phi3_5, in any order.
    phi3_3: |-
      Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_4: |-
      Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_5: |-
      Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi2_3: Do phi3_6, phi3_7 and phi3_8, in any order.
    phi3_6: Do phi4_1, phi4_2 and phi4_3, in any order.
    phi4_1: |-
      Take a photo at m1: at some point, doing photo while at m1.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi4_2: |-
      Take a photo at m4: at some point, doing photo while at m4.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi4_3: |-
      Take a photo at m6: at some point, doing photo while at m6.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi3_7: |-
      Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_8: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at the instant
      right after (which must exist).'
  scenario13:
    phi1_1: Do phi2_1 and phi2_2, in any order.
    phi2_1: Do phi3_1 and phi3_2, in any order.
    phi3_1: |-
      At some point, at desk d5 and staying idle, and from the next instant (which must exist):
        - carrying the bin until emptying the bin (which must come);
        - stay idle at that instant or later.
      Until this task is done, never visit the public area while carrying the bin.
    phi3_2: |-
      At some point, at garbage room g, and:
        - at the next instant (which must exist), at garbage room g and carrying the empty bin;
        - at that instant or later, at desk d5, and at the next instant (which must exist), at desk d5 and staying idle.
    phi2_2: Do phi3_3, phi3_4 and phi3_5, in any order.
    phi3_3: Do phi4_1, phi4_2 and phi4_3, in any order.
    phi4_1: |-
      Take a photo at m1: at some point, doing photo while at m1.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi4_2: |-
      Take a photo at m4: at some point, doing photo while at m4.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi4_3: |-
      Take a photo at m6: at some point, doing photo while at m6.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi3_4: |-
      Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_5: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at the instant
      right after (which must exist).'
  scenario1_seq:
    phi1_1: First do phi2_1, then phi2_2 (at the same instant or later).
    phi2_1: |-
      At some point, at desk d5 and staying idle, and from the next instant (which must exist):
        - carrying the bin until emptying the bin (which must come);
        - stay idle at that instant or later.
      Until this task is done, never visit the public area while carrying the bin.
    phi2_2: |-
      At some point, at garbage room g, and:
        - at the next instant (which must exist), at garbage room g and carrying the empty bin;
        - at that instant or later, at desk d5, and at the next instant (which must exist), at desk d5 and staying idle.
  scenario1or2and3:
    phi1_1: |-
      At some point, phi2_1 or phi2_2 is done.
      Do phi2_3.
    phi2_1: Do phi3_1 and phi3_2, in any order.
    phi3_1: |-
      At some point, at desk d5 and staying idle, and from the next instant (which must exist):
        - carrying the bin until emptying the bin (which must come);
        - stay idle at that instant or later.
      Until this task is done, never visit the public area while carrying the bin.
    phi3_2: |-
      At some point, at garbage room g, and:
        - at the next instant (which must exist), at garbage room g and carrying the empty bin;
        - at that instant or later, at desk d5, and at the next instant (which must exist), at desk d5 and staying idle.
    phi2_2: Do phi3_3, phi3_4 and phi3_5, in any order.
    phi3_3: |-
      Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_4: |-
      Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_5: |-
      Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi2_3: Do phi3_6, phi3_7 and phi3_8, in any order.
    phi3_6: Do phi4_1, phi4_2 and phi4_3, in any order.
    phi4_1: |-
      Take a photo at m1: at some point, doing photo while at m1.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi4_2: |-
      Take a photo at m4: at some point, doing photo while at m4.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi4_3: |-
      Take a photo at m6: at some point, doing photo while at m6.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi3_7: |-
      Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_8: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at the instant
      right after (which must exist).'
  scenario1or2or3:
    phi1_1: At some point, at least one of phi2_1, phi2_2 and phi2_3 is done.
    phi2_1: Do phi3_1 and phi3_2, in any order.
    phi3_1: |-
      At some point, at desk d5 and staying idle, and from the next instant (which must exist):
        - carrying the bin until emptying the bin (which must come);
        - stay idle at that instant or later.
      Until this task is done, never visit the public area while carrying the bin.
    phi3_2: |-
      At some point, at garbage room g, and:
        - at the next instant (which must exist), at garbage room g and carrying the empty bin;
        - at that instant or later, at desk d5, and at the next instant (which must exist), at desk d5 and staying idle.
    phi2_2: Do phi3_3, phi3_4 and phi3_5, in any order.
    phi3_3: |-
      Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_4: |-
      Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_5: |-
      Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi2_3: Do phi3_6, phi3_7 and phi3_8, in any order.
    phi3_6: Do phi4_1, phi4_2 and phi4_3, in any order.
    phi4_1: |-
      Take a photo at m1: at some point, doing photo while at m1.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi4_2: |-
      Take a photo at m4: at some point, doing photo while at m4.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi4_3: |-
      Take a photo at m6: at some point, doing photo while at m6.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi3_7: |-
      Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_8: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at the instant
      right after (which must exist).'
  scenario2:
    phi1_1: Do phi2_1, phi2_2 and phi2_3, in any order.
    phi2_1: |-
      Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi2_2: |-
      Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi2_3: |-
      Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
  scenario23:
    phi1_1: Do phi2_1 and phi2_2, in any order.
    phi2_1: Do phi3_1, phi3_2 and phi3_3, in any order.
    phi3_1: |-
      Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_2: |-
      Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_3: |-
      Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi2_2: Do phi3_4, phi3_5 and phi3_6, in any order.
    phi3_4: Do phi4_1, phi4_2 and phi4_3, in any order.
    phi4_1: |-
      Take a photo at m1: at some point, doing photo while at m1.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi4_2: |-
      Take a photo at m4: at some point, doing photo while at m4.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi4_3: |-
      Take a photo at m6: at some point, doing photo while at m6.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi3_5: |-
      Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi3_6: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at the instant
      right after (which must exist).'
  scenario2_seq:
    phi1_1: First do phi2_1, then phi2_2, then phi2_3 (each at the same instant as the one before it, or later).
    phi2_1: |-
      Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi2_2: |-
      Deliver from p to d7 with carry: from some visit to p, carry holds until d7 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi2_3: |-
      Deliver from p to d5 with carry: from some visit to p, carry holds until d5 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
  scenario3:
    phi1_1: Do phi2_1, phi2_2 and phi2_3, in any order.
    phi2_1: Do phi3_1, phi3_2 and phi3_3, in any order.
    phi3_1: |-
      Take a photo at m1: at some point, doing photo while at m1.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi3_2: |-
      Take a photo at m4: at some point, doing photo while at m4.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi3_3: |-
      Take a photo at m6: at some point, doing photo while at m6.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi2_2: |-
      Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi2_3: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at the instant
      right after (which must exist).'
  scenario3_seq:
    phi1_1: First do phi2_1, then phi2_2, then phi2_3 (each at the same instant as the one before it, or later).
    phi2_1: First do phi3_1, then phi3_2, then phi3_3 (each at the same instant as the one before it, or later).
    phi3_1: |-
      Take a photo at m1: at some point, doing photo while at m1.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi3_2: |-
      Take a photo at m4: at some point, doing photo while at m4.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi3_3: |-
      Take a photo at m6: at some point, doing photo while at m6.
      Until this task is done, whenever at none of m1, m2, m3, m4, m5 and m6, not using the camera.
    phi2_2: |-
      Deliver from d5 to d3 with carry: from some visit to d5, carry holds until d3 is reached, and not at the instant right after (which must exist).
      Until this task is done, never visit the public area while carrying the documents.
    phi2_3: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not at the instant
      right after (which must exist).'
  study_task4:
    phi1_1: |-
      First do phi2_1, then phi2_2 (at the same instant or later).
      First do phi2_3, then phi2_4 (at the same instant or later).
    phi2_1: First reach s_cc, then t_cc (at the same instant or later).
    phi2_2: First reach s_dm, then t_dm (at the same instant or later).
    phi2_3: First reach s_st, then t_st (at the same instant or later).
    phi2_4: First reach s_ht, then t_ht (at the same instant or later).
  study_task4_standard:
    phi: |-
      First reach s_cc, then t_cc (at the same instant or later).
      First reach s_dm, then t_dm (at the same instant or later).
      First reach s_st, then t_st (at the same instant or later).
      First reach s_ht, then t_ht (at the same instant or later).
      t_cc happens, and s_dm does not happen before it.
      t_st happens, and s_ht does not happen before it.
  study_task5:
    phi1_1: First do phi2_1, then phi2_2, then phi2_3 (each at the same instant as the one before it, or later).
    phi2_1: First reach s_cc, then t_cc (at the same instant or later).
    phi2_2: |-
      First reach s_dm, then t_dm (at the same instant or later).
      First reach s_st, then t_st (at the same instant or later).
    phi2_3: First reach s_ht, then t_ht (at the same instant or later).
  study_task5_standard:
    phi: |-
      First reach s_cc, then t_cc (at the same instant or later).
      First reach s_dm, then t_dm (at the same instant or later).
      First reach s_st, then t_st (at the same instant or later).
      First reach s_ht, then t_ht (at the same instant or later).
      t_cc happens, and s_dm does not happen before it.
      t_cc happens, and s_st does not happen before it.
      t_dm happens, and s_ht does not happen before it.
      t_st happens, and s_ht does not happen before it.
study:
  task1.standard: |-
    First reach s_cc, then t_cc (at the same instant or later).
    First reach s_dm, then t_dm (at the same instant or later).
    First reach s_st, then t_st (at the same instant or later).
    t_cc happens, and s_dm does not happen before it.
    t_dm happens, and s_st does not happen before it.
  task1.hierarchical:
    phi1: First do a, then b, then c (each at the same instant as the one before it, or later).
    a: First reach s_cc, then t_cc (at the same instant or later).
    b: First reach s_dm, then t_dm (at the same instant or later).
    c: First reach s_st, then t_st (at the same instant or later).
  task2.standard: |-
    Either first reach s_cc, then t_cc (at the same instant or later), or first reach s_ht, then t_ht (at the same instant or later).
    First reach s_st, then t_st (at the same instant or later).
    s_st does not hold until t_cc or t_ht holds (which must come).
  task2.hierarchical:
    phi1: First do a, then b (at the same instant or later).
    a: Either first reach s_cc, then t_cc (at the same instant or later), or first reach s_ht, then t_ht (at the
      same instant or later).
    b: First reach s_st, then t_st (at the same instant or later).
  task3.standard: |-
    First reach s_cc, then t_cc (at the same instant or later).
    First reach s_dm, then t_dm (at the same instant or later).
    First reach s_st, then t_st (at the same instant or later).
    First reach s_ht, then t_ht (at the same instant or later).
    t_cc happens, and s_st does not happen before it.
    t_dm happens, and s_st does not happen before it.
    t_cc happens, and s_ht does not happen before it.
    t_dm happens, and s_ht does not happen before it.
  task3.hierarchical:
    phi1: First do a, then b (at the same instant or later).
    a: |-
      First reach s_cc, then t_cc (at the same instant or later).
      First reach s_dm, then t_dm (at the same instant or later).
    b: |-
      First reach s_st, then t_st (at the same instant or later).
      First reach s_ht, then t_ht (at the same instant or later).
  task4.standard: |-
    First reach s_cc, then t_cc (at the same instant or later).
    First reach s_dm, then t_dm (at the same instant or later).
    First reach s_st, then t_st (at the same instant or later).
    First reach s_ht, then t_ht (at the same instant or later).
    t_cc happens, and s_dm does not happen before it.
    t_st happens, and s_ht does not happen before it.
  task4.hierarchical:
    phi1: Do a and b, in any order.
    a: First do c, then d (at the same instant or later).
    c: First reach s_cc, then t_cc (at the same instant or later).
    d: First reach s_dm, then t_dm (at the same instant or later).
    b: First do e, then h (at the same instant or later).
    e: First reach s_st, then t_st (at the same instant or later).
    h: First reach s_ht, then t_ht (at the same instant or later).
  task5.standard: |-
    First reach s_cc, then t_cc (at the same instant or later).
    First reach s_dm, then t_dm (at the same instant or later).
    First reach s_st, then t_st (at the same instant or later).
    First reach s_ht, then t_ht (at the same instant or later).
    t_cc happens, and s_dm does not happen before it.
    t_cc happens, and s_st does not happen before it.
    t_dm happens, and s_ht does not happen before it.
    t_st happens, and s_ht does not happen before it.
  task5.hierarchical:
    phi1: First do a, then b, then c (each at the same instant as the one before it, or later).
    a: First reach s_cc, then t_cc (at the same instant or later).
    b: |-
      First reach s_dm, then t_dm (at the same instant or later).
      First reach s_st, then t_st (at the same instant or later).
    c: First reach s_ht, then t_ht (at the same instant or later).
  task6.standard: |-
    At least one of these:
      - all of these:
        - first reach s_cc, then t_cc (at the same instant or later);
        - first reach s_dm, then t_dm (at the same instant or later);
        - t_cc happens, and s_dm does not happen before it;
      - all of these:
        - first reach s_st, then t_st (at the same instant or later);
        - first reach s_ht, then t_ht (at the same instant or later);
        - t_st happens, and s_ht does not happen before it.
  task6.hierarchical:
    phi1: Do a or b (at least one of them).
    a: First do c, then d (at the same instant or later).
    c: First reach s_cc, then t_cc (at the same instant or later).
    d: First reach s_dm, then t_dm (at the same instant or later).
    b: First do e, then h (at the same instant or later).
    e: First reach s_st, then t_st (at the same instant or later).
    h: First reach s_ht, then t_ht (at the same instant or later).
  task7.standard: |-
    First reach s_cc, then t_cc (at the same instant or later).
    First reach s_dm, then t_dm (at the same instant or later).
    First reach s_st, then t_st (at the same instant or later).
    First reach s_ht, then t_ht (at the same instant or later).
    t_dm happens, and s_cc does not happen before it.
    t_st happens, and s_cc does not happen before it.
    t_ht happens, and s_cc does not happen before it.
  task7.hierarchical:
    phi1: First do a, then b (at the same instant or later).
    a: |-
      First reach s_dm, then t_dm (at the same instant or later).
      First reach s_st, then t_st (at the same instant or later).
      First reach s_ht, then t_ht (at the same instant or later).
    b: First reach s_cc, then t_cc (at the same instant or later).
  obj1.standard: |-
    First reach s_cc, then t_cc (at the same instant or later).
    First reach s_st, then t_st (at the same instant or later).
    First reach s_ht, then t_ht (at the same instant or later).
    t_cc happens, and s_st does not happen before it.
    t_st happens, and s_ht does not happen before it.
  obj1.hierarchical:
    phi1: First do a, then b, then c (each at the same instant as the one before it, or later).
    a: First reach s_cc, then t_cc (at the same instant or later).
    b: First reach s_st, then t_st (at the same instant or later).
    c: First reach s_ht, then t_ht (at the same instant or later).
  obj2.standard: |-
    First reach s_dm, then t_dm (at the same instant or later).
    First reach s_ht, then t_ht (at the same instant or later).
    First reach s_cc, then t_cc (at the same instant or later).
    t_dm happens, and s_cc does not happen before it.
    t_ht happens, and s_cc does not happen before it.
  obj2.hierarchical:
    phi1: First do a, then b (at the same instant or later).
    a: |-
      First reach s_dm, then t_dm (at the same instant or later).
      First reach s_ht, then t_ht (at the same instant or later).
    b: First reach s_cc, then t_cc (at the same instant or later).
  obj3.standard: |-
    Either first reach s_cc, then t_cc (at the same instant or later), or first reach s_dm, then t_dm (at the same instant or later).
    First reach s_st, then t_st (at the same instant or later).
    First reach s_ht, then t_ht (at the same instant or later).
    s_st does not hold until t_cc or t_dm holds (which must come).
    s_ht does not hold until t_cc or t_dm holds (which must come).
  obj3.hierarchical:
    phi1: First do a, then b (at the same instant or later).
    a: Either first reach s_cc, then t_cc (at the same instant or later), or first reach s_dm, then t_dm (at the
      same instant or later).
    b: |-
      First reach s_st, then t_st (at the same instant or later).
      First reach s_ht, then t_ht (at the same instant or later).
  obj4.standard: |-
    First reach s_dm, then t_dm (at the same instant or later).
    First reach s_cc, then t_cc (at the same instant or later).
    First reach s_ht, then t_ht (at the same instant or later).
    First reach s_st, then t_st (at the same instant or later).
    t_dm happens, and s_cc does not happen before it.
    t_dm happens, and s_ht does not happen before it.
    t_cc happens, and s_st does not happen before it.
    t_ht happens, and s_st does not happen before it.
  obj4.hierarchical:
    phi1: First do a, then b, then c (each at the same instant as the one before it, or later).
    a: First reach s_dm, then t_dm (at the same instant or later).
    b: |-
      First reach s_cc, then t_cc (at the same instant or later).
      First reach s_ht, then t_ht (at the same instant or later).
    c: First reach s_st, then t_st (at the same instant or later).
  trace1.standard: |-
    First reach s_cc, then t_cc (at the same instant or later).
    First reach s_dm, then t_dm (at the same instant or later).
    t_cc happens, and s_dm does not happen before it.
  trace2.standard: |-
    First reach s_cc, then t_cc (at the same instant or later).
    First reach s_dm, then t_dm (at the same instant or later).
    t_cc happens, and s_dm does not happen before it.
  trace3.standard: |-
    Either first reach s_st, then t_st (at the same instant or later), or first reach s_ht, then t_ht (at the same instant or later).
    Never reach s_cc.
# --- Issue 22, section 1: readings a roboticist understands at first glance ----------------------
# Every expected reading of `formulas`, `patterns` and `files` below was written by hand BEFORE the
# code that produces it (the commit adding this section holds nothing else), each checked against
# the formula's meaning on finite traces (LTL_f: X is strong, N weak, U needs its right side).
# Conventions: a name alone is a condition ("a holds"); "at that instant or later" includes the
# instant; "(which must exist)" is the strong X, "if there is one" the weak N; "(which must come)"
# the strong U; an indented list shows nesting, one sentence per line shows the conjuncts.
# `world` reads names as that world's (its words: "desk d5", "carrying the bin"); `specs` are
# names of tasks.
formulas:
  # the issue's cases, verbatim
  - formula: "!G !a"
    reading: Reach a.
  - formula: X X a
    reading: At the third instant (which must exist), a holds.
  - formula: false R a
    reading: a holds at every instant.
  - formula: a R b R c
    reading: 'At every instant until a holds (that instant included), or to the end if that never
      comes: c holds until b holds (that instant included), or to the end if that never comes.'
  - formula: G ((carry & d5) -> F d10)
    reading: Whenever carry and d5 hold, reach d10 at that instant or later.
  - formula: G ((carry & d5) -> F d10)
    world: office
    reading: Whenever carrying the documents and at desk d5, visit desk d10 at that instant or later.
  - formula: a & b U c
    reading: |-
      At the first instant, a holds.
      b holds until c holds (which must come).
  - formula: a
    reading: At the first instant, a holds.
  - formula: F (phi2_1 & F phi2_2 & F phi2_3)
    specs: [phi2_1, phi2_2, phi2_3]
    reading: At some point, phi2_1 is done, and from then on, do phi2_2 and phi2_3, in any order.
  - formula: F phi2_1 & F phi2_2
    specs: [phi2_1, phi2_2]
    reading: Do phi2_1 and phi2_2, in any order.
  - formula: G X a
    reading: 'No run satisfies this: every run has a last instant, where “at the next instant (which
      must exist), a holds” fails.'
  # read after merging main: the pattern end_at (branch patterns) names it;
  # written first as: At the last instant, a holds. On a finite run, “at every instant, reach a at that instant or later” comes down to this.
  - formula: G F a
    reading: 'a holds when the run ends, at its last instant. On a finite run, “at every instant, reach a at that
      instant or later” comes down to this.'
  # read after merging main: the pattern end_at (branch patterns) names it;
  # written first as: At the last instant, a holds. On a finite run, “at some point, at every instant from then on, a holds” comes down to this.
  - formula: F G a
    reading: 'a holds when the run ends, at its last instant. On a finite run, “at some point, at every instant
      from then on, a holds” comes down to this.'
  - formula: F (d11 & guide U (m6 & X !guide))
    world: office
    reading: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not
      at the instant right after (which must exist).'
  - formula: F (d11 & guide U (m6 & X !guide))
    reading: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not
      at the instant right after (which must exist).'
  - formula: F (p & carry U (d10 & X !carry))
    world: office
    reading: 'Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached,
      and not at the instant right after (which must exist).'
  # simplified before reading (each an equivalence on finite traces)
  - formula: "!F !a"
    reading: a holds at every instant.
  - formula: "!!a"
    reading: At the first instant, a holds.
  - formula: "!F a"
    reading: Never reach a.
  - formula: "!G a"
    reading: At some point, a does not hold.
  - formula: "!X a"
    reading: At the second instant, if there is one, a does not hold.
  - formula: "!N a"
    reading: At the second instant (which must exist), a does not hold.
  - formula: true U a
    reading: Reach a.
  - formula: false U a
    reading: At the first instant, a holds.
  - formula: a W false
    reading: a holds at every instant.
  - formula: false W a
    reading: At the first instant, a holds.
  - formula: true R a
    reading: At the first instant, a holds.
  - formula: F F a
    reading: Reach a.
  - formula: G G !a
    reading: Never reach a.
  - formula: "!(a -> F b)"
    reading: |-
      At the first instant, a holds.
      Never reach b.
  - formula: true & F a
    reading: Reach a.
  - formula: false | G a
    reading: a holds at every instant.
  - formula: "true"
    reading: Every run satisfies this.
  - formula: "false"
    reading: No run satisfies this.
  - formula: F N a
    reading: 'Every run satisfies this: at the last instant there is no next one, so “at the next instant,
      if there is one, a holds” is true there.'
  # read after merging main: the pattern end_at (branch patterns) names it;
  # written first as: At the last instant, a holds.
  - formula: G (last -> a)
    reading: 'a holds when the run ends, at its last instant.'
  # read after merging main: the pattern end_at (branch patterns) names it;
  # written first as: At the last instant, a holds.
  - formula: F (a & last)
    reading: 'a holds when the run ends, at its last instant.'
  # read after merging main: the pattern end_at (branch patterns) names it;
  # written first as: At the last instant, a holds.
  - formula: F (a & N false)
    reading: 'a holds when the run ends, at its last instant.'
  # where the finite meaning differs from the infinite one
  - formula: G N a
    reading: At every instant after the first, a holds.
  - formula: N G a
    reading: At every instant after the first, a holds.
  - formula: X G a
    reading: At every instant after the first (and there must be one), a holds.
  - formula: F X a
    reading: At some instant after the first, a holds.
  - formula: X F a
    reading: At some instant after the first, a holds.
  - formula: last
    reading: The run has exactly one instant.
  - formula: "!last"
    reading: The run has at least two instants.
  - formula: X last
    reading: The run has exactly two instants.
  # read after merging main: the pattern end_at (branch patterns) names it;
  # written first as: At the last instant, at desk d5. On a finite run, “at every instant, visit desk d5 at that instant or later” comes down to this.
  - formula: G F d5
    world: office
    reading: 'At desk d5 when the run ends, at its last instant. On a finite run, “at every instant, visit
      desk d5 at that instant or later” comes down to this.'
  # next instants
  - formula: G (a -> X b)
    reading: Whenever a holds, b holds at the next instant, which must exist.
  - formula: G (a -> N b)
    reading: Whenever a holds, at the next instant, if there is one, b holds.
  - formula: G (a -> X X b)
    reading: Whenever a holds, two instants later (which must exist), b holds.
  - formula: X a & N b
    reading: |-
      At the second instant (which must exist), a holds.
      At the second instant, if there is one, b holds.
  - formula: X X X a
    reading: At the fourth instant (which must exist), a holds.
  - formula: N N a
    reading: At the third instant, if there is one, a holds.
  - formula: X (a U b)
    reading: From the second instant (which must exist), a holds until b holds (which must come).
  - formula: X (a & F b)
    reading: At the second instant (which must exist), a holds, and reach b at that instant or later.
  - formula: a & X (b & X c)
    reading: |-
      At the first instant, a holds.
      At the second instant (which must exist), b holds, and at the next instant (which must exist), c holds.
  # structure instead of brackets
  - formula: F (a & X b)
    reading: At some point, a holds, and at the next instant (which must exist), b holds.
  - formula: F (a & X X b)
    reading: At some point, a holds, and two instants later (which must exist), b holds.
  - formula: F (a & N b)
    reading: At some point, a holds, and at the next instant, if there is one, b holds.
  - formula: F (a & G b)
    reading: At some point, a holds, and at every instant from then on, b holds.
  - formula: F (a & G !b)
    reading: At some point, a holds, and from then on, never reach b.
  - formula: F (a & F b & F c)
    reading: At some point, a holds, and from then on, reach b and c, in any order.
  - formula: F (a & X b & F c)
    reading: |-
      At some point, a holds, and:
        - at the next instant (which must exist), b holds;
        - reach c at that instant or later.
  - formula: F (a & (b U c))
    reading: At some point, a holds, and from then on, b holds until c holds (which must come).
  - formula: F (g & X (g & emptybin) & F (d5 & X (d5 & default)))
    world: office
    reading: |-
      At some point, at garbage room g, and:
        - at the next instant (which must exist), at garbage room g and carrying the empty bin;
        - at that instant or later, at desk d5, and at the next instant (which must exist), at desk d5 and staying idle.
  - formula: F (d5 & default & X ((carrybin U dispose) & F default))
    world: office
    reading: |-
      At some point, at desk d5 and staying idle, and from the next instant (which must exist):
        - carrying the bin until emptying the bin (which must come);
        - stay idle at that instant or later.
  - formula: G (a -> F (b & X c))
    reading: Whenever a holds, at that instant or later, b holds, and at the next instant (which must
      exist), c holds.
  - formula: G (a -> (b U c))
    reading: Whenever a holds, b holds until c holds (which must come).
  - formula: G (a -> (b W c))
    reading: Whenever a holds, b holds until c holds, or to the end if that never comes.
  - formula: G (a -> !b U c)
    reading: Whenever a holds, c happens, and b does not happen before it.
  # read after merging main: the pattern universality_after (branch patterns) names it;
  # written first as: Whenever a holds, at every instant from then on, b holds.
  - formula: G (a -> G b)
    reading: Once a happens, b holds from then on.
  - formula: a U (b & X c)
    reading: |-
      a holds until an instant (which must come) where:
        - b holds;
        - at the next instant (which must exist), c holds.
  - formula: (a & b) U c
    reading: a and b hold until c holds (which must come).
  - formula: a W b
    reading: a holds until b holds, or to the end if that never comes.
  - formula: a R b
    reading: b holds until a holds (that instant included), or to the end if that never comes.
  - formula: "!(a U b)"
    reading: It is not the case that a holds until b holds (which must come).
  - formula: a -> F b
    reading: If a holds at the first instant, then reach b at some point.
  - formula: a | F b
    reading: Either a holds at the first instant, or reach b at some point.
  - formula: F a | G b
    reading: Either reach a at some point, or at every instant, b holds.
  # conditions
  - formula: G (a | b)
    reading: At every instant, a or b holds.
  - formula: G !(a & b)
    reading: At every instant, a and b do not both hold.
  - formula: G !(a | b)
    reading: At every instant, neither a nor b holds.
  # read after merging main: the pattern bound_reaction (branch patterns) names it;
  # written first as: At every instant, a holds exactly when b holds.
  - formula: G (a <-> b)
    reading: b holds exactly at the instants a holds.
  - formula: F (a & b)
    reading: At some point, a and b hold.
  - formula: F (a | b)
    reading: At some point, a or b holds.
  - formula: F (a & !b)
    reading: At some point, a holds and b does not hold.
  - formula: d5 & default
    world: office
    reading: At the first instant, at desk d5 and staying idle.
  - formula: G (!(m1 | m2 | m3) -> !camera)
    world: office
    reading: Whenever at none of m1, m2 and m3, not using the camera.
  # one sentence per conjunct, patterns first
  - formula: F a & G !b & G (c -> F d)
    reading: |-
      Reach a.
      Never reach b.
      Whenever c holds, d holds then or later.
  - formula: F a & F b & G !c
    reading: |-
      Reach a and b, in any order.
      Never reach c.
  - formula: (a U b) & G c
    reading: |-
      a holds until b holds (which must come).
      c holds at every instant.
  - formula: a & F b & G c
    reading: |-
      At the first instant, a holds.
      Reach b.
      c holds at every instant.
  - formula: (F a | F b) & F c
    reading: |-
      Reach a or b (at least one of them).
      Reach c.
  - formula: G (a -> F b) & G (b -> F c)
    reading: |-
      Whenever a holds, b holds then or later.
      Whenever b holds, c holds then or later.
  - formula: G (a -> b) & F c
    reading: |-
      Whenever a holds, b holds at the same instant.
      Reach c.
  - formula: G (a -> G !b)
    reading: Once a happens, b never holds from then on.
  - formula: "!(F a & F b)"
    reading: 'a and b do not both happen: at most one of them ever holds.'
  - formula: F a -> F b
    reading: If a ever happens, b happens too (before, at or after it).
  - formula: "!b W a"
    reading: b does not happen before a (a need not happen, and then neither does b).
  - formula: "!b U a"
    reading: a happens, and b does not happen before it.
  - formula: "!a U (a & N G !a)"
    reading: a holds at exactly one instant.
  - formula: G (a -> X (!a U b))
    reading: Whenever a holds, b holds strictly later, before a holds again.
  - formula: F a | F b
    reading: Reach a or b (at least one of them).
  - formula: F (a & F b)
    reading: First reach a, then b (at the same instant or later).
  - formula: F (a & F (b & F c))
    reading: First reach a, then b, then c (each at the same instant as the one before it, or later).
  # world words
  - formula: G (carrybin -> !public)
    world: office
    reading: Never visit the public area while carrying the bin.
  - formula: G !public
    world: office
    reading: Never visit the public area.
  - formula: F d5 & F d7
    world: office
    reading: Visit desk d5 and desk d7, in any order.
  - formula: F (d5 & F d7)
    world: office
    reading: First visit desk d5, then desk d7 (at the same instant or later).
  - formula: F (d5 & F (d7 & F d10))
    world: office
    reading: First visit desk d5, then desk d7, then desk d10 (each at the same instant as the one before
      it, or later).
  - formula: F (d5 & X d7)
    world: office
    reading: At some point, at desk d5, and at the next instant (which must exist), at desk d7.
  - formula: F (m1 & photo)
    world: office
    reading: 'Take a photo at m1: at some point, doing photo while at m1.'
  - formula: carrybin U dispose
    world: office
    reading: Carrying the bin until emptying the bin (which must come).
  - formula: F (p & carry U (d10 & X !carry)) & G (carry -> !public)
    world: office
    reading: |-
      Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached, and not at the instant right after (which must exist).
      Never visit the public area while carrying the documents.
# Patterns filled with names and read back (`hltl pattern NAME HOLE=...` pasted into `hltl explain`).
patterns:
  - pattern: strict_ordered_visit
    holes: {l: [a, b]}
    reading: First reach a, then b; none of them before the one listed before it, and none again before
      the next one is reached (each next one strictly later).
  - pattern: sequenced_visit
    holes: {l: [a, b]}
    reading: First reach a, then b (at the same instant or later).
  - pattern: guide
    holes: {from: d11, to: m6}
    reading: 'Guide from d11 to m6: from some visit to d11, guide holds until m6 is reached, and not
      at the instant right after (which must exist).'
# Spec files: a leaf's safety conjunct binds until the leaf completes (Alg. 1; issue 21).
files:
  - text: |
      root = F a & F b
      a = F x & G !y
      b = F z
    readings:
      root: Do a and b, in any order.
      a: |-
        Reach x.
        Until this task is done, never reach y.
      b: Reach z.
  - text: |
      @world office
      root = F t
      t = F (p & carry U (d10 & X !carry)) & G (carry -> !public)
    readings:
      root: Do t.
      t: |-
        Deliver from p to d10 with carry: from some visit to p, carry holds until d10 is reached, and not at the instant right after (which must exist).
        Until this task is done, never visit the public area while carrying the documents.
  - text: |
      root = F (a & F b)
      a = G (x -> F y) & F x
      b = G F z
    readings:
      root: First do a, then b (at the same instant or later).
      a: |-
        Until this task is done, whenever x holds, y holds then or later.
        Reach x.
      # read after merging main: the pattern end_at (branch patterns) names it; written first as:
      # At the last instant, z holds. On a finite run, “at every instant, reach z at that instant or later” ...
      b: 'z holds when the run ends, at its last instant. On a finite run, “at every instant, reach z at that
        instant or later” comes down to this.'
