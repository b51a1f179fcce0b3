# The user study of Luo & Liu, "Hierarchical LTL_f" (IEEE T-RO 2025), Sec. "User Study on
# Understanding": a robot arm sorts blocks from source locations (s_*) to targets (t_*).
# Shapes: cc circle, dm diamond, st star, ht heart.  Tasks 4 and 5 of the subjective part are
# the paper's; the others are written in the same spirit.  Format: docs/studies.md.
study:
  id: hltl-user-study
  title: Which is easier to read - standard or hierarchical LTL_f?
  version: 2
  time_limit: null            # seconds per item; null: no limit
  notation: unicode           # formulas as participants read them: unicode (◇ □ 𝒰) or ascii (F G U)

propositions: [s_cc, t_cc, s_dm, t_dm, s_st, t_st, s_ht, t_ht]

pages:
  - id: consent
    kind: consent
    title: Taking part
    text: >
      This survey asks how easy temporal-logic formulas are to read. It takes about 20 minutes.
      We record your answers and how long each takes, under a pseudonymous code.
      We collect no personal information. You can stop at any time.

  - id: intro
    kind: instructions
    title: Linear temporal logic on a sorting task
    text: >
      A robot arm moves blocks from their source locations to their targets. There are four
      blocks: circle (cc), diamond (dm), star (st) and heart (ht). The proposition s_cc is true
      when the arm picks the circle at its source, t_cc when it drops the circle at its target;
      likewise for the other shapes.


      A formula describes which sequences of robot actions complete a task, with the
      operators in the first table below (p and q stand for any formula).


      A hierarchical specification splits a task into named sub-tasks. The first line is the
      whole task, written over the names of its sub-tasks; each sub-task is a formula over the
      propositions. "Eventually a, and after it eventually b" over sub-tasks a and b means:
      complete a, and later b.
    operators: true          # the operators the items use, in the study's notation
    examples:
      - formula: F (s_cc & F t_cc)
        explanation: Place the circle - pick it at its source, and later drop it at its target.
      - formula: F (s_cc & F t_cc) & F (s_dm & F t_dm)
        explanation: Place the circle and the diamond, in any order.
      - formula: (!s_dm U t_cc) & F (s_dm & F t_dm)
        explanation: Do not pick the diamond before the circle is placed; then place the diamond.

  - id: subjective-intro
    kind: instructions
    title: "Part 1: which formula is clearer?"
    text: >
      Each question gives a task in words, a standard formula and a hierarchical specification.
      Pick the one that is easier to understand and represents the task more clearly.
      There is no right or wrong answer.

  - id: objective-intro
    kind: instructions
    title: "Part 2: what does the formula say?"
    text: >
      Each question shows one formula (standard or hierarchical) and four instructions.
      Pick the instruction the formula describes. Exactly one is right.

  - id: trace-intro
    kind: instructions
    title: "Part 3: does the robot complete the task?"
    text: >
      Each question shows a formula and what the robot did, step by step.
      Decide whether this run satisfies the formula.

  - id: thanks
    kind: instructions
    title: Thank you
    text: That is all. Thank you for taking part.

items:
  # --- Part 1: preference (subjective), 7 tasks ------------------------------------------------
  - id: task1
    kind: preference
    prompt: Place the circle, then the diamond, and then the star.
    forms:
      standard: >-
        F(s_cc & F t_cc) & F(s_dm & F t_dm) & F(s_st & F t_st) & (!s_dm U t_cc) & (!s_st U t_dm)
      hierarchical: |
        L1: phi1 = F (a & F (b & F c))
        L2: a = F (s_cc & F t_cc)
            b = F (s_dm & F t_dm)
            c = F (s_st & F t_st)

  - id: task2
    kind: preference
    prompt: Place either the circle or the heart (one of them is enough), and then the star.
    forms:
      standard: >-
        (F(s_cc & F t_cc) | F(s_ht & F t_ht)) & F(s_st & F t_st) & (!s_st U (t_cc | t_ht))
      hierarchical: |
        L1: phi1 = F (a & F b)
        L2: a = F (s_cc & F t_cc) | F (s_ht & F t_ht)
            b = F (s_st & F t_st)

  - id: task3
    kind: preference
    prompt: >-
      Place the circle and the diamond in any order, and after both are placed, place the star and
      the heart in any order.
    forms:
      standard: >-
        F(s_cc & F t_cc) & F(s_dm & F t_dm) & F(s_st & F t_st) & F(s_ht & F t_ht) & (!s_st U t_cc)
        & (!s_st U t_dm) & (!s_ht U t_cc) & (!s_ht U t_dm)
      hierarchical: |
        L1: phi1 = F (a & F b)
        L2: a = F (s_cc & F t_cc) & F (s_dm & F t_dm)
            b = F (s_st & F t_st) & F (s_ht & F t_ht)

  - id: task4              # the paper's task 4 prompt; it prints no formulas for it, these are ours
                           # (samples/specs/study_task4.hltl is a two-level variant)
    kind: preference
    prompt: Place the circle, diamond, star and heart. Diamond should be after circle and heart should be after star.
    forms:
      standard: >-
        F(s_cc & F t_cc) & F(s_dm & F t_dm) & F(s_st & F t_st) & F(s_ht & F t_ht) & (!s_dm U t_cc)
        & (!s_ht U t_st)
      hierarchical: |
        L1: phi1 = F a & F b
        L2: a = F (c & F d)
            b = F (e & F h)
        L3: c = F (s_cc & F t_cc)
            d = F (s_dm & F t_dm)
            e = F (s_st & F t_st)
            h = F (s_ht & F t_ht)

  - id: task5              # the paper's task 5, verbatim
    kind: preference
    prompt: First place the circle, then place diamond and star in any order, and lastly place the heart.
    forms:
      standard: >-
        F(s_cc & F t_cc) & F(s_dm & F t_dm) & F(s_st & F t_st) & F(s_ht & F t_ht) & (!s_dm U t_cc)
        & (!s_st U t_cc) & (!s_ht U t_dm) & (!s_ht U t_st)
      hierarchical: |
        L1: phi1 = F (a & F (b & F c))
        L2: a = F (s_cc & F t_cc)
            b = F (s_dm & F t_dm) & F (s_st & F t_st)
            c = F (s_ht & F t_ht)

  - id: task6
    kind: preference
    prompt: >-
      Do one of two routines: either place the circle and then the diamond, or place the star and
      then the heart.
    forms:
      standard: >-
        (F(s_cc & F t_cc) & F(s_dm & F t_dm) & (!s_dm U t_cc)) | (F(s_st & F t_st) & F(s_ht & F t_ht)
        & (!s_ht U t_st))
      hierarchical: |
        L1: phi1 = F a | F b
        L2: a = F (c & F d)
            b = F (e & F h)
        L3: c = F (s_cc & F t_cc)
            d = F (s_dm & F t_dm)
            e = F (s_st & F t_st)
            h = F (s_ht & F t_ht)

  - id: task7
    kind: preference
    prompt: Place all four blocks, the diamond, star and heart in any order, and the circle last.
    forms:
      standard: >-
        F(s_cc & F t_cc) & F(s_dm & F t_dm) & F(s_st & F t_st) & F(s_ht & F t_ht) & (!s_cc U t_dm)
        & (!s_cc U t_st) & (!s_cc U t_ht)
      hierarchical: |
        L1: phi1 = F (a & F b)
        L2: a = F (s_dm & F t_dm) & F (s_st & F t_st) & F (s_ht & F t_ht)
            b = F (s_cc & F t_cc)

  - id: attention1
    kind: attention
    prompt: "To show that you read each question: which block has the short name 'st'?"
    options: [circle, diamond, star, heart]
    correct: 2

  # --- Part 2: choice (objective), 4 tasks x 2 forms = 8 questions ------------------------------
  - id: obj1
    kind: choice
    forms:
      standard: >-
        F(s_cc & F t_cc) & F(s_st & F t_st) & F(s_ht & F t_ht) & (!s_st U t_cc) & (!s_ht U t_st)
      hierarchical: |
        L1: phi1 = F (a & F (b & F c))
        L2: a = F (s_cc & F t_cc)
            b = F (s_st & F t_st)
            c = F (s_ht & F t_ht)
    options:
      - Place the circle, then the star, and then the heart.
      - Place the circle, the star and the heart in any order.
      - Place the heart, then the star, and then the circle.
      - Place the circle, and then either the star or the heart.
    correct: 0

  - id: obj2
    kind: choice
    forms:
      standard: >-
        F(s_dm & F t_dm) & F(s_ht & F t_ht) & F(s_cc & F t_cc) & (!s_cc U t_dm) & (!s_cc U t_ht)
      hierarchical: |
        L1: phi1 = F (a & F b)
        L2: a = F (s_dm & F t_dm) & F (s_ht & F t_ht)
            b = F (s_cc & F t_cc)
    options:
      - Place the circle first, and then the diamond and the heart in any order.
      - Place the diamond, then the heart, and then the circle.
      - Place the diamond and the heart in any order, and after both, the circle.
      - Place the diamond or the heart, and then the circle.
    correct: 2

  - id: obj3
    kind: choice
    forms:
      standard: >-
        (F(s_cc & F t_cc) | F(s_dm & F t_dm)) & F(s_st & F t_st) & F(s_ht & F t_ht)
        & (!s_st U (t_cc | t_dm)) & (!s_ht U (t_cc | t_dm))
      hierarchical: |
        L1: phi1 = F (a & F b)
        L2: a = F (s_cc & F t_cc) | F (s_dm & F t_dm)
            b = F (s_st & F t_st) & F (s_ht & F t_ht)
    options:
      - Place the circle and the diamond, and then the star or the heart.
      - Place the circle or the diamond, and then the star and the heart in any order.
      - Place the circle or the diamond, then the star, and then the heart.
      - Place the star and the heart in any order, and then the circle or the diamond.
    correct: 1

  - id: obj4
    kind: choice
    forms:
      standard: >-
        F(s_dm & F t_dm) & F(s_cc & F t_cc) & F(s_ht & F t_ht) & F(s_st & F t_st) & (!s_cc U t_dm)
        & (!s_ht U t_dm) & (!s_st U t_cc) & (!s_st U t_ht)
      hierarchical: |
        L1: phi1 = F (a & F (b & F c))
        L2: a = F (s_dm & F t_dm)
            b = F (s_cc & F t_cc) & F (s_ht & F t_ht)
            c = F (s_st & F t_st)
    options:
      - Place the diamond, then the circle, then the heart, and lastly the star.
      - Place the star first, then the circle and the heart in any order, and lastly the diamond.
      - Place the diamond and the star, and then the circle or the heart.
      - Place the diamond first, then the circle and the heart in any order, and lastly the star.
    correct: 3

  - id: attention2
    kind: attention
    prompt: This is an attention check. Please pick the last option.
    options:
      - The robot places the circle first.
      - The robot places the heart first.
      - The robot places no block.
      - I am reading carefully.
    correct: 3

  # --- Part 3: traces (standard formulas) -------------------------------------------------------
  - id: trace1
    kind: trace
    prompt: The robot picks and places the blocks as shown. Does this run complete the task?
    formula: F (s_cc & F t_cc) & F (s_dm & F t_dm) & (!s_dm U t_cc)
    trace: [[s_cc], [t_cc], [s_dm], [t_dm]]
    satisfies: true

  - id: trace2
    kind: trace
    prompt: The robot picks and places the blocks as shown. Does this run complete the task?
    formula: F (s_cc & F t_cc) & F (s_dm & F t_dm) & (!s_dm U t_cc)
    trace: [[s_dm], [t_dm], [s_cc], [t_cc]]
    satisfies: false

  - id: trace3
    kind: trace
    prompt: The robot picks and places the blocks as shown. Does this run complete the task?
    formula: (F (s_st & F t_st) | F (s_ht & F t_ht)) & G !s_cc
    trace: [[s_ht], [], [t_ht]]
    satisfies: true

groups:
  - id: subjective
    items: [task1, task2, task3, task4, task5, task6, task7, attention1]
    counterbalance_forms: true          # which form is shown first, balanced per participant
  - id: objective
    items: [obj1, obj2, obj3, obj4, attention2]
    shuffle: true
    no_adjacent_same_task: true         # the two forms of one task are never next to each other
  - id: traces
    items: [trace1, trace2, trace3]
    shuffle: true

flow: [consent, intro, subjective-intro, subjective, objective-intro, objective, trace-intro, traces, thanks]
