# The mission-pattern library: robotic mission patterns (Menghi et al., TSE 2019, PsALM),
# property patterns (Dwyer et al., ICSE 1999) and Declare templates (van der Aalst et al.),
# all read on finite traces (LTL_f: X is strong, N weak; U needs its right side in the trace).
#
# A template is a formula of the language with holes:
#   {h}                          the value of hole h (a proposition or spec name)
#   [l each &: BODY]             BODY once per item of list hole l (joined by &), {l} the item
#   [l pairs &: BODY]            BODY once per neighbouring pair of l, {l} the first, {l+} the next
#   [l chain: STEP; LAST]        STEP per item with @ standing for the chain of the rest; LAST for the last
# An English template uses {h} (the name), {visit h} (visit d5 / do carry / do *a* / reach x),
# {at h} (at d5 / doing carry / *a* is done / x), {l and}, {l or}, {l then}, {visit l and} ...
# for lists, and {l many: TEXT} (TEXT only when l has two items or more).
# examples: holes filled with names, traces (one list of propositions per instant) that
# must satisfy the instantiated formula and traces that must not; the test suite checks them
# with grammar.semantics.  recognise: false marks a pattern whose formula is another's (it is
# offered for writing, the other one reads).

patterns:
  # --- movement (PsALM core movement patterns) -----------------------------------------------
  - name: visit
    category: movement
    source: PsALM visit; Dwyer existence; Declare existence (one item)
    description: Visit every location of the list at some point, in any order.
    holes: [{name: l, kind: proposition, list: true}]
    template: "[l each &: F {l}]"
    english: "{Visit l and}{l many:, in any order}."
    examples:
      holes: {l: [a, b]}
      satisfy: [[[a], [b]], [[b], [], [a]], [[a, b]]]
      violate: [[], [[a]], [[b], [b]]]

  - name: choice
    category: movement
    source: Declare choice; the study's "either ... or ..." tasks
    description: Visit at least one of the locations of the list.
    holes: [{name: l, kind: proposition, list: true, min: 2}]
    template: "[l each |: F {l}]"
    english: "{Visit l or} (at least one of them)."
    examples:
      holes: {l: [a, b]}
      satisfy: [[[a]], [[b]], [[a], [b]]]
      violate: [[], [[c]]]

  - name: sequenced_visit
    category: movement
    source: PsALM sequenced visit
    description: Visit the locations in the order of the list (each at the same instant as the one before or later); other visits in between are allowed.
    holes: [{name: l, kind: proposition, list: true, min: 2}]
    template: "[l chain: F ({l} & @); F {l}]"
    english: "{Visit l then}."
    examples:
      holes: {l: [a, b, c]}
      satisfy: [[[a], [b], [c]], [[c], [a], [b, c]], [[a, b, c]]]
      violate: [[[c], [b], [a]], [[a], [c], [b]], [[a], [b]]]

  - name: ordered_visit
    category: movement
    source: PsALM ordered visit
    description: A sequenced visit in which no location is visited before the one listed before it.
    holes: [{name: l, kind: proposition, list: true, min: 2}]
    template: "[l chain: F ({l} & @); F {l}] & [l pairs &: !{l+} U {l}]"
    english: "{Visit l then}, and none of them before the one listed before it has been visited."
    examples:
      holes: {l: [a, b, c]}
      satisfy: [[[a], [b], [c]], [[a, b], [c]], [[a], [a], [b], [a], [c]]]
      violate: [[[b], [a], [b], [c]], [[a], [c], [b], [c]], [[a], [b]]]

  - name: strict_ordered_visit
    category: movement
    source: PsALM strict ordered visit
    description: An ordered visit in which no location is visited again before the next one is reached.
    holes: [{name: l, kind: proposition, list: true, min: 2}]
    template: "[l chain: F ({l} & @); F {l}] & [l pairs &: !{l+} U {l}] & [l pairs &: !{l} U ({l} & X (!{l} U {l+}))]"
    english: "{Visit l then}; none of them before the one listed before it, and none again before the next one is reached (each next one strictly later)."
    examples:
      holes: {l: [a, b, c]}
      satisfy: [[[a], [b], [c]], [[a], [], [b], [], [c]]]
      violate: [[[a], [a], [b], [c]], [[a], [b], [b], [c]], [[a, b, c]], [[b], [a], [b], [c]]]

  - name: pick_place
    category: movement
    source: the paper's Example 1 (pick at s, place at t); the formula of a sequenced visit of two
    description: Go to the source s, then (or at the same time) to the target t, as for picking an item up at s and placing it at t.
    holes: [{name: s, kind: region}, {name: t, kind: region}]
    template: "F ({s} & F {t})"
    english: "Visit {s}, then (or at the same time) {t}: a pick at {s} and a place at {t}."
    recognise: false
    examples:
      holes: {s: s_a, t: t_a}
      satisfy: [[[s_a], [t_a]], [[s_a, t_a]], [[t_a], [s_a], [], [t_a]]]
      violate: [[[t_a], [s_a]], [], [[s_a]]]

  # --- avoidance (PsALM avoidance patterns) ---------------------------------------------------
  - name: avoid
    category: avoidance
    source: PsALM global avoidance; Dwyer absence (globally); Declare absence
    description: Never visit the location (the proposition never holds).
    holes: [{name: l, kind: region}]
    template: "G !{l}"
    english: "Never {visit l}."
    examples:
      holes: {l: a}
      satisfy: [[], [[b], []], [[b]]]
      violate: [[[a]], [[b], [a]]]

  - name: avoid_while
    category: avoidance
    source: PsALM restricted avoidance (a condition instead of a count)
    description: Never visit the location while the condition holds.
    holes: [{name: c, kind: proposition}, {name: l, kind: region}]
    template: "G ({c} -> !{l})"
    english: "Never {visit l} while {at c}."
    examples:
      holes: {c: carry, l: public}
      satisfy: [[[carry], [public]], [[public], [carry]], []]
      violate: [[[carry, public]], [[], [public, carry]]]

  - name: absence_before
    category: avoidance
    source: Dwyer absence (before a scope)
    description: If q ever happens, p does not happen before the first q.
    holes: [{name: p, kind: proposition}, {name: q, kind: proposition}]
    template: "F {q} -> !{p} U {q}"
    english: "If {q} ever happens, {p} does not happen before it."
    examples:
      holes: {p: a, q: b}
      satisfy: [[[b], [a]], [[a]], [], [[a, b]]]
      violate: [[[a], [b]], [[], [a], [], [b]]]

  - name: absence_after
    category: avoidance
    source: Dwyer absence (after a scope)
    description: Once q has happened, p never holds again (nor at the instant of q).
    holes: [{name: p, kind: proposition}, {name: q, kind: proposition}]
    template: "G ({q} -> G !{p})"
    english: "Once {q} happens, {p} never holds from then on."
    examples:
      holes: {p: a, q: b}
      satisfy: [[[a], [b]], [[a]], [], [[b], []]]
      violate: [[[b], [a]], [[a, b]], [[b], [], [a]]]

  # --- triggers (PsALM trigger patterns, Dwyer response) -------------------------------------
  - name: response
    category: trigger
    source: Dwyer response; PsALM delayed reaction; Declare response
    description: Whenever t holds, r holds then or later.
    holes: [{name: t, kind: proposition}, {name: r, kind: proposition}]
    template: "G ({t} -> F {r})"
    english: "Whenever {t} holds, {r} holds then or later."
    examples:
      holes: {t: a, r: b}
      satisfy: [[[a], [b]], [[a, b]], [], [[b], [a], [], [b]]]
      violate: [[[a]], [[b], [a]], [[a], [b], [a]]]

  - name: instant_reaction
    category: trigger
    source: PsALM instantaneous reaction
    description: Whenever t holds, r holds at the same instant.
    holes: [{name: t, kind: proposition}, {name: r, kind: proposition}]
    template: "G ({t} -> {r})"
    english: "Whenever {t} holds, {r} holds at the same instant."
    examples:
      holes: {t: a, r: b}
      satisfy: [[[a, b]], [[b], []], [], [[a, b], [b]]]
      violate: [[[a]], [[a, b], [a]]]

  - name: prompt_reaction
    category: trigger
    source: PsALM prompt reaction; Declare chain response
    description: Whenever t holds, r holds at the next instant (so t never holds at the last one).
    holes: [{name: t, kind: proposition}, {name: r, kind: proposition}]
    template: "G ({t} -> X {r})"
    english: "Whenever {t} holds, {r} holds at the next instant, which must exist."
    examples:
      holes: {t: a, r: b}
      satisfy: [[[a], [b]], [[a], [a, b], [b]], []]
      violate: [[[a]], [[a], []], [[a, b]]]

  - name: chain_response
    category: declare
    source: Declare chain response (the formula of prompt_reaction)
    description: Whenever a holds, b holds at the next instant.
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "G ({a} -> X {b})"
    english: "Whenever {a} holds, {b} holds at the next instant, which must exist."
    recognise: false
    examples:
      holes: {a: a, b: b}
      satisfy: [[[a], [b]], []]
      violate: [[[a]], [[a], [a]]]

  # --- office tasks (the paper's scenarios) ---------------------------------------------------
  - name: guide
    category: office
    source: the paper's office scenario 3 (guide a person)
    description: Guide someone from one place to another, with the world's action 'guide' on all the way and off right after arriving.
    holes: [{name: from, kind: region}, {name: to, kind: region}]
    template: "F ({from} & guide U ({to} & X !guide))"
    english: "Guide from {from} to {to}: from some visit to {from}, guide holds until {to} is reached, and not at the instant right after."
    examples:
      holes: {from: d11, to: m6}
      satisfy: [[[d11, guide], [guide], [m6], []], [[d11, guide], [m6, guide], []]]
      violate: [[[d11, guide], [], [m6], []], [[d11, guide], [m6], [guide]], [[d11, guide], [m6]]]

  - name: deliver
    category: office
    source: the paper's office scenarios 2 and 3 (documents)
    description: Pick an item up at one place and carry it to another with an action that is on all the way and off right after arriving.
    holes: [{name: from, kind: region}, {name: to, kind: region}, {name: action, kind: action}]
    template: "F ({from} & {action} U ({to} & X !{action}))"
    english: "Deliver from {from} to {to} with {action}: from some visit to {from}, {action} holds until {to} is reached, and not at the instant right after."
    examples:
      holes: {from: p, to: d10, action: carry}
      satisfy: [[[p, carry], [carry], [d10], []], [[p, carry], [d10, carry], []], [[], [p, carry], [d10], [d10]]]
      violate: [[[p, carry], [], [d10], []], [[p, carry], [d10], [carry]], [[p, carry], [d10]], [[carry], [d10], []]]

  - name: take_photo
    category: office
    source: the paper's office scenario 3 (photos in meeting rooms)
    description: Take a photo in a room (the world's action 'photo' at that place).
    holes: [{name: room, kind: region}]
    template: "F ({room} & photo)"
    english: "Take a photo at {room}: at some point, doing photo while at {room}."
    examples:
      holes: {room: m1}
      satisfy: [[[m1, photo]], [[m1], [m1, photo]]]
      violate: [[[m1], [photo]], []]

  # --- order and counting (Dwyer, Declare) ----------------------------------------------------
  - name: precedence
    category: order
    source: Dwyer precedence; Declare precedence
    description: q does not happen before p (weak; p need not happen, and then neither does q).
    holes: [{name: p, kind: proposition}, {name: q, kind: proposition}]
    template: "!{q} W {p}"
    english: "{q} does not happen before {p} ({p} need not happen, and then neither does {q})."
    examples:
      holes: {p: a, q: b}
      satisfy: [[[a], [b]], [], [[a, b]], [[c]]]
      violate: [[[b], [a]], [[b]]]

  - name: must_precede
    category: order
    source: the study's standard formulas (precedence with existence)
    description: p happens, and q does not happen before it.
    holes: [{name: p, kind: proposition}, {name: q, kind: proposition}]
    template: "!{q} U {p}"
    english: "{p} happens, and {q} does not happen before it."
    examples:
      holes: {p: a, q: b}
      satisfy: [[[a], [b]], [[a, b]], [[], [a]]]
      violate: [[[b], [a]], [], [[c]]]

  - name: succession
    category: declare
    source: Declare succession
    description: Every a is followed (then or later) by b, and b does not happen before a.
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "G ({a} -> F {b}) & !{b} W {a}"
    english: "Whenever {a} holds, {b} holds then or later; and {b} does not happen before {a}."
    examples:
      holes: {a: a, b: b}
      satisfy: [[[a], [b]], [], [[a, b]]]
      violate: [[[b], [a], [b]], [[a]], [[a], [b], [a]]]

  - name: alternate_response
    category: declare
    source: Declare alternate response
    description: After each a, b follows strictly later, before a holds again.
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "G ({a} -> X (!{a} U {b}))"
    english: "Whenever {a} holds, {b} holds strictly later, before {a} holds again."
    examples:
      holes: {a: a, b: b}
      satisfy: [[[a], [b], [a], [b]], [], [[b]]]
      violate: [[[a], [a], [b]], [[a, b]], [[a]]]

  - name: responded_existence
    category: declare
    source: Declare responded existence
    description: If a ever happens, b happens too (before, with or after it).
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "F {a} -> F {b}"
    english: "If {a} ever happens, {b} happens too (before, at or after it)."
    examples:
      holes: {a: a, b: b}
      satisfy: [[[b], [a]], [[a], [b]], []]
      violate: [[[a]], [[a], []]]

  - name: coexistence
    category: declare
    source: Declare co-existence
    description: a and b both happen at some point, or neither does.
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "F {a} <-> F {b}"
    english: "Either both {a} and {b} happen at some point, or neither does."
    examples:
      holes: {a: a, b: b}
      satisfy: [[[a], [b]], [], [[b, a]]]
      violate: [[[a]], [[b]]]

  - name: not_coexistence
    category: declare
    source: Declare not co-existence
    description: a and b do not both happen.
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "!(F {a} & F {b})"
    english: "{a} and {b} do not both happen: at most one of them ever holds."
    examples:
      holes: {a: a, b: b}
      satisfy: [[[a]], [[b]], []]
      violate: [[[a], [b]], [[a, b]]]

  - name: not_succession
    category: declare
    source: Declare not succession
    description: After a, b never happens (not at the instant of a either).
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "G ({a} -> !F {b})"
    english: "Once {a} holds, {b} never holds from then on."
    examples:
      holes: {a: a, b: b}
      satisfy: [[[b], [a]], []]
      violate: [[[a], [b]], [[a, b]]]

  - name: exactly_once
    category: order
    source: Declare exactly 1
    description: p holds at exactly one instant.
    holes: [{name: p, kind: proposition}]
    template: "!{p} U ({p} & N G !{p})"
    english: "{p} holds at exactly one instant."
    examples:
      holes: {p: a}
      satisfy: [[[a]], [[], [a], []], [[b], [a]]]
      violate: [[], [[a], [a]], [[a], [], [a]]]

  - name: universality
    category: order
    source: Dwyer universality (globally)
    description: p holds at every instant.
    holes: [{name: p, kind: proposition}]
    template: "G {p}"
    english: "{p} holds at every instant."
    examples:
      holes: {p: a}
      satisfy: [[[a]], [[a], [a, b]], []]
      violate: [[[a], []], [[b]]]

  - name: init
    category: declare
    source: Declare init
    description: a holds at the first instant.
    holes: [{name: a, kind: proposition}]
    template: "{a}"
    english: "{a} holds at the first instant."
    recognise: false
    examples:
      holes: {a: a}
      satisfy: [[[a]], [[a], []]]
      violate: [[[], [a]], []]

not_adapted:
  - name: patrolling
    source: PsALM patrolling, strict/fair patrolling
    formula: "G F l1 & ... & G F ln"
    why: >-
      On a finite trace, G F l only says that l holds at the last instant, not that the robot keeps
      coming back. Use visit (every location at least once) or sequenced_visit / ordered_visit for
      one round in order; more rounds are written out (a visit pattern per round, in a sequence).
  - name: sequenced_patrolling
    source: PsALM sequenced / ordered patrolling
    formula: "G F (l1 & F (l2 & ... F ln))"
    why: >-
      The same: a finite trace ends, so "forever again" has no finite-trace meaning. One round is
      sequenced_visit; a number of rounds is that many sequenced visits in a row.
  - name: bounded_existence
    source: Dwyer bounded existence; PsALM bounded reaction and delay
    formula: "counting occurrences or instants"
    why: >-
      LTL_f has no counters; a bound of k is written with k nested operators. Use exactly_once for
      one occurrence; larger bounds are better written as separate leaves.
