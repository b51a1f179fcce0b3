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
# {at h} (at desk d5 / carrying the bin / t is done / x holds), {l and}, {l or}, {l then}, {visit l and} ...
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
    office: {l: [d5, d7]}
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
    office: {l: [m1, m2]}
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
    office: {l: [p, d10, g]}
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
    office: {l: [d5, g, d7]}
    examples:
      holes: {l: [a, b, c]}
      satisfy: [[[a], [b], [c]], [[a, b], [c]], [[a], [a], [b], [a], [c]]]
      violate: [[[b], [a], [b], [c]], [[a], [c], [b], [c]], [[a], [b]]]

  - name: strict_ordered_visit
    category: movement
    source: PsALM strict ordered visit
    description: An ordered visit in which no location is visited again before the next one is reached.
    holes: [{name: l, kind: proposition, list: true, min: 2}]
    # the sequenced visit is implied: !l2 U l1 makes l1 happen first, !l1 U (l1 & X (!l1 U l2)) l2 after it
    template: "[l pairs &: !{l+} U {l}] & [l pairs &: !{l} U ({l} & X (!{l} U {l+}))]"
    english: "{Visit l then}; none of them before the one listed before it, and none again before the next one is reached (each next one strictly later)."
    office: {l: [d5, g]}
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
    office: {s: p, t: d10}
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
    office: {l: public}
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
    office: {c: carrybin, l: public}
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
    office: {p: public, q: g}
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
    office: {p: k, q: docked}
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
    office: {t: carrybin, r: g}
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
    office: {t: m1, r: camera}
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
    office: {t: dispose, r: emptybin}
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
    office: {a: camera, b: photo}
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
    office: {from: d11, to: m6}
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
    office: {from: p, to: d10, action: carry}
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
    office: {room: m1}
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
    office: {p: camera, q: photo}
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
    office: {p: p, q: d10}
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
    office: {a: carrybin, b: dispose}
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
    office: {a: carrybin, b: g}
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
    office: {a: carrybin, b: g}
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
    office: {a: m1, b: m2}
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
    office: {a: k, b: public}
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
    office: {a: dispose, b: carrybin}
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
    office: {p: e}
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
    office: {p: "!public"}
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
    office: {a: e}
    examples:
      holes: {a: a}
      satisfy: [[[a]], [[a], []]]
      violate: [[[], [a]], []]

  # --- counting (Declare existence / absence / exactly, with a count) -------------------------
  - name: existence_n
    category: declare
    source: "Declare existence(n) (Pesic 2008; Montali et al., ACM TWEB 2010: existence(n, a) = F (a & X existence(n-1, a)), existence(1, a) = F a; LTLf as De Giacomo, De Masellis, Montali, AAAI 2014 read it)"
    description: a holds at n instants or more (n from 1 to 9; existence(1) is F a).
    holes: [{name: a, kind: proposition}, {name: n, kind: number}]
    template: "[n times: F ({a} & X @); F {a}]"
    english: "{a} holds at {n} instants or more."
    states: "n + 1"
    office: {a: k, n: 2}
    examples:
      holes: {a: a, n: 2}
      satisfy: [[[a], [a]], [[a], [], [b, a]], [[b], [a], [a], [a]]]
      violate: [[], [[a]], [[a], [b]], [[b], [a, b]]]

  - name: absence_n
    category: declare
    source: "Declare absence(n) (absence(n, a) = !existence(n, a); absence(2, a) = !F (a & X F a), at most once, as in AAAI 2014, Table 1)"
    description: a holds at fewer than n instants (absence(1) never, absence(2) at most once; n from 1 to 9).
    holes: [{name: a, kind: proposition}, {name: n, kind: number}]
    template: "![n times: F ({a} & X @); F {a}]"
    english: "{a} holds at fewer than {n} instants."
    states: "n"
    office: {a: public, n: 2}
    examples:
      holes: {a: a, n: 2}
      satisfy: [[], [[a]], [[b], [a], [b]]]
      violate: [[[a], [a]], [[a], [], [a]], [[a], [b], [a, b]]]

  - name: exactly_n
    category: declare
    source: "Declare exactly(n) (Montali et al., ACM TWEB 2010: exactly(n, a) = existence(n, a) & absence(n+1, a))"
    description: a holds at exactly n instants (n from 1 to 9; exactly(1) is exactly_once).
    holes: [{name: a, kind: proposition}, {name: n, kind: number}]
    template: "[n times: !{a} U ({a} & X (@)); !{a} U ({a} & N G !{a})]"
    english: "{a} holds at exactly {n} instants."
    states: "n + 1"
    office: {a: d5, n: 2}
    examples:
      holes: {a: a, n: 2}
      satisfy: [[[a], [a]], [[], [a], [b], [a], []]]
      violate: [[], [[a]], [[a], [a], [a]], [[a], [], [a], [a]]]

  # --- Declare binary templates ---------------------------------------------------------------
  - name: exclusive_choice
    category: declare
    source: "Declare exclusive choice (AAAI 2014, Table 1: (F a | F b) & !(F a & F b))"
    description: Exactly one of a and b happens at some point; not both, not neither.
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "(F {a} | F {b}) & !(F {a} & F {b})"
    english: "Either {a} or {b} happens at some point, but not both."
    office: {a: m1, b: m2}
    examples:
      holes: {a: a, b: b}
      satisfy: [[[a]], [[b], [c]], [[a], [a]]]
      violate: [[], [[a], [b]], [[a, b]], [[c]]]

  - name: alternate_precedence
    category: declare
    source: "Declare alternate precedence (AAAI 2014, Table 1: ((!b U a) | G !b) & G (b -> X ((!b U a) | G !b))); read on finite traces with the next weak, N, so b may end the run"
    description: Each b has an a before it (or at the same instant), with no other b in between.
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "(!{b} W {a}) & G ({b} -> N (!{b} W {a}))"
    english: "Each {b} comes after an {a} (or with it), and no other {b} comes in between."
    office: {a: p, b: d10}
    examples:
      holes: {a: a, b: b}
      satisfy: [[[a], [b], [a], [b]], [], [[a, b], [a, b]], [[a], [b]]]
      violate: [[[b]], [[a], [b], [b]], [[a], [b], [], [b]]]

  - name: alternate_succession
    category: declare
    source: "Declare alternate succession (AAAI 2014, Table 1: alternate response & alternate precedence), the precedence read with N as in alternate_precedence"
    description: a and b alternate -- after each a, b strictly later and before the next a; each b after an a, with no other b in between.
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "G ({a} -> X (!{a} U {b})) & (!{b} W {a}) & G ({b} -> N (!{b} W {a}))"
    english: "{a} and {b} alternate: after each {a}, {b} strictly later and before the next {a}; each {b} after an {a} (or with it), with no other {b} in between."
    office: {a: p, b: d10}
    examples:
      holes: {a: a, b: b}
      satisfy: [[[a], [b], [a], [b]], [], [[a], [], [b]]]
      violate: [[[a]], [[a], [a], [b]], [[b]], [[a], [b], [b]]]

  - name: chain_precedence
    category: declare
    source: "Declare chain precedence (AAAI 2014, Table 1: G (X b -> a))"
    description: b holds (after the first instant) only right after a.
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "G (X {b} -> {a})"
    english: "Whenever {b} holds after the first instant, {a} holds at the instant just before."
    office: {a: camera, b: photo}
    examples:
      holes: {a: a, b: b}
      satisfy: [[[a], [b]], [[b]], [[a], [b, a], [b]], []]
      violate: [[[], [b]], [[a], [b], [b]]]

  - name: chain_succession
    category: declare
    source: "Declare chain succession (AAAI 2014, Table 1: G (a <-> X b)); the formula of PsALM's bound delay, which reads it"
    description: a holds exactly at the instants right before b holds (so a never holds at the last instant).
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "G ({a} <-> X {b})"
    english: "{a} holds exactly at the instants right before {b} holds."
    recognise: false
    office: {a: camera, b: photo}
    examples:
      holes: {a: a, b: b}
      satisfy: [[[a], [b]], [[b]], []]
      violate: [[[a]], [[], [b]], [[a], []]]

  - name: not_chain_succession
    category: declare
    source: "Declare not chain succession (AAAI 2014, Table 1: G (a -> X !b)); read on finite traces with the next weak, N, so a may end the run"
    description: b never holds at the instant right after a.
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "G ({a} -> N !{b})"
    english: "{b} never holds at the instant right after {a}."
    office: {a: dispose, b: k}
    examples:
      holes: {a: a, b: b}
      satisfy: [[[a]], [[a], [], [b]], [[b], [a]], [[a, b], [a]]]
      violate: [[[a], [b]], [[], [a], [a, b]]]

  - name: responded_absence
    category: declare
    source: "Declare responded absence (Pesic's Declare templates: F a -> !F b; the same traces as not co-existence)"
    description: If a ever happens, b never happens (before or after it).
    holes: [{name: a, kind: proposition}, {name: b, kind: proposition}]
    template: "F {a} -> !F {b}"
    english: "If {a} ever happens, {b} never happens."
    office: {a: carrybin, b: k}
    examples:
      holes: {a: a, b: b}
      satisfy: [[[a]], [[b]], [], [[a], [c]]]
      violate: [[[a], [b]], [[b], [a]], [[a, b]]]

  # --- PsALM: wait, bound reactions, restricted avoidance ------------------------------------
  - name: wait
    category: trigger
    source: "PsALM wait (Menghi et al., TSE 2019: l U p; an infinite-trace form, the same on finite traces)"
    description: Stay at a location until a condition holds, which must come.
    holes: [{name: l, kind: region}, {name: p, kind: proposition}]
    template: "{l} U {p}"
    english: "{At l} at every instant until {p} holds, which must come."
    recognise: false
    office: {l: e, p: guide}
    examples:
      holes: {l: e, p: c}
      satisfy: [[[e], [e], [c]], [[c]], [[e], [e, c], []]]
      violate: [[[e], []], [[e], [e]], [[], [c]]]

  - name: bound_reaction
    category: trigger
    source: "PsALM bound reaction (Menghi et al., TSE 2019: G (p <-> r); an infinite-trace form, the same on finite traces)"
    description: r holds exactly at the instants p holds (a counteraction every time, and only when, p).
    holes: [{name: p, kind: proposition}, {name: r, kind: proposition}]
    template: "G ({p} <-> {r})"
    english: "{r} holds exactly at the instants {p} holds."
    office: {p: m1, r: camera}
    examples:
      holes: {p: a, r: b}
      satisfy: [[[a, b], []], [], [[c], [a, b, c]]]
      violate: [[[a]], [[b]], [[a, b], [b]]]

  - name: bound_delay
    category: trigger
    source: "PsALM bound delay (Menghi et al., TSE 2019: G (p <-> X r); an infinite-trace form: read on a finite run ended by an empty end, X stays strong, so p never holds at the last instant)"
    description: r holds exactly at the instants right after p holds (so p never holds at the last instant).
    holes: [{name: p, kind: proposition}, {name: r, kind: proposition}]
    template: "G ({p} <-> X {r})"
    english: "{r} holds exactly at the instants right after {p} holds, so {p} never holds at the last instant."
    office: {p: d5, r: photo}
    examples:
      holes: {p: a, r: b}
      satisfy: [[[a], [b]], [[a], [a, b], [b]], [[b]], []]
      violate: [[[a]], [[a], []], [[], [b]]]

  - name: lower_restricted_avoidance
    category: avoidance
    source: "PsALM lower restricted avoidance (Menghi et al., TSE 2019: F (l & X F (l & ... X F l)), n copies of l; the formula of Declare existence(n), which reads it)"
    description: Be at the location at n instants or more (counted in instants, so staying two instants counts two; n from 1 to 9).
    holes: [{name: l, kind: region}, {name: n, kind: number}]
    template: "[n times: F ({l} & X @); F {l}]"
    english: "{At l} at {n} instants or more."
    recognise: false
    states: "n + 1"
    office: {l: k, n: 3}
    examples:  # PsALM's own example runs (their final loop dropped): at least 3 times
      holes: {l: l1, n: 3}
      satisfy: [[[l1], [l4], [l3], [l1], [l4], [l1]]]
      violate: [[[l4], [l3], [l2], [l2], [l4]], [[l1], [l4], [l1]]]

  - name: upper_restricted_avoidance
    category: avoidance
    source: "PsALM upper restricted avoidance (Menghi et al., TSE 2019: !F (l & X F (l & ... X F l)); at most n, so n + 1 copies of l, as the pattern's example says: four visits break 'at most 3')"
    description: Be at the location at n instants or fewer (counted in instants; n from 1 to 9).
    holes: [{name: l, kind: region}, {name: n, kind: number}]
    template: "![n+1 times: F ({l} & X @); F {l}]"
    english: "{At l} at {n} instants or fewer."
    recognise: false
    states: "n + 1"
    office: {l: public, n: 1}
    examples:  # PsALM's own example runs: at most 3 times
      holes: {l: l1, n: 3}
      satisfy: [[[l4], [l3], [l1], [l2], [l4]], [[l1], [l1], [l1]], []]
      violate: [[[l1], [l4], [l1], [l3], [l1], [l4], [l1]]]

  - name: exact_restricted_avoidance
    category: avoidance
    source: "PsALM exact restricted avoidance (Menghi et al., TSE 2019: !l U (l & X (!l U (l & ... X G !l))), an infinite-trace form: on a finite run ended by an empty end its last X is weak, N, so the run may end at the n-th visit; the formula of Declare exactly(n))"
    description: Be at the location at exactly n instants (counted in instants; n from 1 to 9).
    holes: [{name: l, kind: region}, {name: n, kind: number}]
    template: "[n times: !{l} U ({l} & X (@)); !{l} U ({l} & N G !{l})]"
    english: "{At l} at exactly {n} instants."
    recognise: false
    states: "n + 1"
    office: {l: d5, n: 2}
    examples:  # PsALM's own example runs: exactly 3 times
      holes: {l: l1, n: 3}
      satisfy: [[[l1], [l4], [l3], [l1], [l4], [l1]], [[l1], [l1], [l1]]]
      violate: [[[l4], [l3], [l2], [l2], [l4]], [[l1], [l1], [l1], [l1]]]

  # --- PSP scopes (Dwyer, Avrunin, Corbett, ICSE 1999; the LTL mappings of the PSP site) -------
  # Each template is PSP's LTL mapping; read on finite traces (strong U, weak W) it is the same as
  # on the run followed by an empty end (the tests check it), so it is its finite-trace form.
  - name: absence_between
    category: scope
    source: "Dwyer absence, between q and r (PSP LTL mapping: G ((q & !r & F r) -> (!p U r)))"
    description: From each q that has an r after it, p does not hold until that r.
    holes: [{name: p, kind: proposition}, {name: q, kind: proposition}, {name: r, kind: proposition}]
    template: "G (({q} & !{r} & F {r}) -> (!{p} U {r}))"
    english: "Whenever {q} holds with {r} still to come, {p} does not hold from then until {r}."
    office: {p: public, q: d5, r: g}
    examples:
      holes: {p: a, q: b, r: c}
      satisfy: [[[b], [], [c], [a]], [[b], [a]], [[a], [b], [c]]]
      violate: [[[b], [a], [c]], [[b, a], [c]]]

  - name: absence_after_until
    category: scope
    source: "Dwyer absence, after q until r (PSP LTL mapping: G ((q & !r) -> (!p W r)))"
    description: From each q, p does not hold until r, or to the end if r never comes.
    holes: [{name: p, kind: proposition}, {name: q, kind: proposition}, {name: r, kind: proposition}]
    template: "G (({q} & !{r}) -> (!{p} W {r}))"
    english: "Whenever {q} holds (and {r} does not), {p} does not hold from then until {r}, or to the end if {r} never comes."
    office: {p: public, q: carrybin, r: dispose}
    examples:
      holes: {p: a, q: b, r: c}
      satisfy: [[[b], [], [c], [a]], [[a], [b], []], [[b, c, a]]]
      violate: [[[b], [a]], [[b], [], [a], [c]]]

  - name: existence_before
    category: scope
    source: "Dwyer existence, before r (PSP LTL mapping: !r W (p & !r))"
    description: If r ever happens, p happens before the first r.
    holes: [{name: p, kind: proposition}, {name: r, kind: proposition}]
    template: "!{r} W ({p} & !{r})"
    english: "If {r} ever happens, {p} happens before the first {r}."
    office: {p: p, r: d10}
    examples:
      holes: {p: a, r: c}
      satisfy: [[[a], [c]], [], [[b]], [[a], [], [c]]]
      violate: [[[c]], [[], [c], [a]], [[a, c]]]

  - name: existence_after
    category: scope
    source: "Dwyer existence, after q (PSP LTL mapping: G !q | F (q & F p))"
    description: If q ever happens, p happens at or after it.
    holes: [{name: p, kind: proposition}, {name: q, kind: proposition}]
    template: "G !{q} | F ({q} & F {p})"
    english: "If {q} ever happens, {p} happens then or later."
    office: {p: g, q: d5}
    examples:
      holes: {p: a, q: b}
      satisfy: [[[b], [a]], [], [[a]], [[b, a]]]
      violate: [[[b]], [[a], [b]]]

  - name: existence_between
    category: scope
    source: "Dwyer existence, between q and r (PSP LTL mapping: G ((q & !r) -> (!r W (p & !r))))"
    description: From each q, p happens before the next r (if an r comes).
    holes: [{name: p, kind: proposition}, {name: q, kind: proposition}, {name: r, kind: proposition}]
    template: "G (({q} & !{r}) -> (!{r} W ({p} & !{r})))"
    english: "Whenever {q} holds (and {r} does not), {p} happens before the next {r}, if an {r} comes."
    office: {p: photo, q: m1, r: m2}
    examples:
      holes: {p: a, q: b, r: c}
      satisfy: [[[b], [a], [c]], [[b]], [[c], [b, a]]]
      violate: [[[b], [c]], [[b], [], [c], [a]]]

  - name: existence_after_until
    category: scope
    source: "Dwyer existence, after q until r (PSP LTL mapping: G ((q & !r) -> (!r U (p & !r))))"
    description: From each q, p happens, and before the next r if an r comes.
    holes: [{name: p, kind: proposition}, {name: q, kind: proposition}, {name: r, kind: proposition}]
    template: "G (({q} & !{r}) -> (!{r} U ({p} & !{r})))"
    english: "Whenever {q} holds (and {r} does not), {p} happens later or then, before any next {r}."
    office: {p: photo, q: camera, r: docked}
    examples:
      holes: {p: a, q: b, r: c}
      satisfy: [[[b], [a], [c]], [[b, a]], []]
      violate: [[[b]], [[b], [c], [a]]]

  - name: universality_before
    category: scope
    source: "Dwyer universality, before r (PSP LTL mapping: F r -> (p U r))"
    description: If r ever happens, p holds at every instant before it.
    holes: [{name: p, kind: proposition}, {name: r, kind: proposition}]
    template: "F {r} -> ({p} U {r})"
    english: "If {r} ever happens, {p} holds at every instant before it."
    office: {p: carry, r: d10}
    examples:
      holes: {p: a, r: c}
      satisfy: [[[a], [c]], [[c]], [[b]], [[a], [a], [c], []]]
      violate: [[[a], [], [c]], [[], [c]]]

  - name: universality_after
    category: scope
    source: "Dwyer universality, after q (PSP LTL mapping: G (q -> G p))"
    description: Once q happens, p holds from then on.
    holes: [{name: p, kind: proposition}, {name: q, kind: proposition}]
    template: "G ({q} -> G {p})"
    english: "Once {q} happens, {p} holds from then on."
    office: {p: "!public", q: d5}
    examples:
      holes: {p: a, q: b}
      satisfy: [[[], [b, a], [a]], [], [[c]]]
      violate: [[[b]], [[b, a], []]]

  - name: universality_between
    category: scope
    source: "Dwyer universality, between q and r (PSP LTL mapping: G ((q & !r & F r) -> (p U r)))"
    description: From each q that has an r after it, p holds until that r.
    holes: [{name: p, kind: proposition}, {name: q, kind: proposition}, {name: r, kind: proposition}]
    template: "G (({q} & !{r} & F {r}) -> ({p} U {r}))"
    english: "Whenever {q} holds with {r} still to come, {p} holds from then until {r}."
    office: {p: carry, q: p, r: d10}
    examples:
      holes: {p: a, q: b, r: c}
      satisfy: [[[b, a], [a], [c], []], [[b], []], []]
      violate: [[[b, a], [], [c]], [[b], [c]]]

  - name: universality_after_until
    category: scope
    source: "Dwyer universality, after q until r (PSP LTL mapping: G ((q & !r) -> (p W r)))"
    description: From each q, p holds until r, or to the end if r never comes.
    holes: [{name: p, kind: proposition}, {name: q, kind: proposition}, {name: r, kind: proposition}]
    template: "G (({q} & !{r}) -> ({p} W {r}))"
    english: "Whenever {q} holds (and {r} does not), {p} holds from then until {r}, or to the end if {r} never comes."
    office: {p: guide, q: d11, r: m6}
    examples:
      holes: {p: a, q: b, r: c}
      satisfy: [[[b, a], [a], [c], []], [[b, a], [a]], []]
      violate: [[[b, a], [], [c]], [[b]]]

  - name: precedence_before
    category: scope
    source: "Dwyer precedence, before r (PSP LTL mapping: F r -> (!p U (s | r)))"
    description: If r ever happens, p does not hold before s or r does.
    holes: [{name: s, kind: proposition}, {name: p, kind: proposition}, {name: r, kind: proposition}]
    template: "F {r} -> (!{p} U ({s} | {r}))"
    english: "If {r} ever happens, {p} does not hold until {s} or {r} does."
    office: {s: camera, p: photo, r: docked}
    examples:
      holes: {s: a, p: b, r: c}
      satisfy: [[[a], [b], [c]], [[b]], [[c], [b]], [[], [a, b], [c]]]
      violate: [[[b], [a], [c]], [[], [b], [c]]]

  - name: precedence_after
    category: scope
    source: "Dwyer precedence, after q (PSP LTL mapping: G !q | F (q & (!p W s)); from some q, not necessarily the first)"
    description: q never happens, or from some instant with q, p does not hold before s does (or ever).
    holes: [{name: s, kind: proposition}, {name: p, kind: proposition}, {name: q, kind: proposition}]
    template: "G !{q} | F ({q} & (!{p} W {s}))"
    english: "{q} never happens, or from some instant with {q}, {p} does not hold until {s} does (or ever)."
    office: {s: camera, p: photo, q: m1}
    examples:
      holes: {s: a, p: b, q: c}
      satisfy: [[[c], [a], [b]], [[b]], [[c]], [[b], [c], []]]
      violate: [[[c], [b], [a]], [[c, b]]]

  - name: precedence_between
    category: scope
    source: "Dwyer precedence, between q and r (PSP LTL mapping: G ((q & !r & F r) -> (!p U (s | r))))"
    description: From each q that has an r after it, p does not hold before s or that r does.
    holes: [{name: s, kind: proposition}, {name: p, kind: proposition}, {name: q, kind: proposition}, {name: r, kind: proposition}]
    template: "G (({q} & !{r} & F {r}) -> (!{p} U ({s} | {r})))"
    english: "Whenever {q} holds with {r} still to come, {p} does not hold until {s} or {r} does."
    office: {s: k, p: d3, q: e, r: d4}
    examples:
      holes: {s: a, p: b, q: c, r: d}
      satisfy: [[[c], [a], [b], [d]], [[c], [b]], [[c], [d], [b]]]
      violate: [[[c], [b], [d]], [[c, b], [a], [d]]]

  - name: precedence_after_until
    category: scope
    source: "Dwyer precedence, after q until r (PSP LTL mapping: G ((q & !r) -> (!p W (s | r))))"
    description: From each q, p does not hold before s or r does (or ever).
    holes: [{name: s, kind: proposition}, {name: p, kind: proposition}, {name: q, kind: proposition}, {name: r, kind: proposition}]
    template: "G (({q} & !{r}) -> (!{p} W ({s} | {r})))"
    english: "Whenever {q} holds (and {r} does not), {p} does not hold until {s} or {r} does, if ever."
    office: {s: camera, p: photo, q: m1, r: docked}
    examples:
      holes: {s: a, p: b, q: c, r: d}
      satisfy: [[[c], [a], [b]], [[c], []], [[c], [d], [b]]]
      violate: [[[c], [b]], [[c], [], [b], [a]]]

  - name: response_before
    category: scope
    source: "Dwyer response, before r (PSP LTL mapping: F r -> (p -> (!r U (s & !r))) U r)"
    description: If r ever happens, every p before it is followed (then or later) by s, still before r.
    holes: [{name: p, kind: proposition}, {name: s, kind: proposition}, {name: r, kind: proposition}]
    template: "F {r} -> (({p} -> (!{r} U ({s} & !{r}))) U {r})"
    english: "If {r} ever happens, every {p} before it is followed, then or later, by {s} before {r}."
    office: {p: d5, s: g, r: docked}
    examples:
      holes: {p: a, s: b, r: c}
      satisfy: [[[a], [b], [c]], [[a]], [[c], [a]], [[a, b], [c]]]
      violate: [[[a], [c]], [[a], [c], [b]]]

  - name: response_after
    category: scope
    source: "Dwyer response, after q (PSP LTL mapping: G (q -> G (p -> F s)))"
    description: Once q happens, whenever p holds, s holds then or later.
    holes: [{name: p, kind: proposition}, {name: s, kind: proposition}, {name: q, kind: proposition}]
    template: "G ({q} -> G ({p} -> F {s}))"
    english: "Once {q} happens, whenever {p} holds, {s} holds then or later."
    office: {p: carrybin, s: g, q: d5}
    examples:
      holes: {p: a, s: b, q: c}
      satisfy: [[[a], [c]], [[c], [a], [b]], []]
      violate: [[[c], [a]], [[c, a], [b], [a]]]

  - name: response_between
    category: scope
    source: "Dwyer response, between q and r (PSP LTL mapping: G ((q & !r & F r) -> (p -> (!r U (s & !r))) U r))"
    description: From each q that has an r after it, every p until that r is followed (then or later) by s before the r.
    holes: [{name: p, kind: proposition}, {name: s, kind: proposition}, {name: q, kind: proposition}, {name: r, kind: proposition}]
    template: "G (({q} & !{r} & F {r}) -> (({p} -> (!{r} U ({s} & !{r}))) U {r}))"
    english: "Whenever {q} holds with {r} still to come, every {p} until {r} is followed, then or later, by {s} before {r}."
    office: {p: m1, s: photo, q: camera, r: docked}
    examples:
      holes: {p: a, s: b, q: c, r: d}
      satisfy: [[[c], [a], [b], [d]], [[c], [a]], [[a], [c], [d]]]
      violate: [[[c], [a], [d]], [[c, a], [d], [b]]]

  - name: response_after_until
    category: scope
    source: "Dwyer response, after q until r (PSP LTL mapping: G ((q & !r) -> ((p -> (!r U (s & !r))) W r)))"
    description: From each q, every p until r (or to the end) is followed (then or later) by s, before r.
    holes: [{name: p, kind: proposition}, {name: s, kind: proposition}, {name: q, kind: proposition}, {name: r, kind: proposition}]
    template: "G (({q} & !{r}) -> (({p} -> (!{r} U ({s} & !{r}))) W {r}))"
    english: "Whenever {q} holds (and {r} does not), every {p} until {r} (or to the end) is followed, then or later, by {s} before {r}."
    office: {p: d5, s: g, q: carrybin, r: docked}
    examples:
      holes: {p: a, s: b, q: c, r: d}
      satisfy: [[[c], [a], [b], [d]], [[c], [d], [a]], [[c]]]
      violate: [[[c], [a]], [[c], [a], [d], [b]]]

  # --- how a run ends (robot ends) --------------------------------------------------------------
  - name: end_at
    category: ends
    source: "Declare end, 'a is the last to occur' (LTLf: F (a & last), last being !X true as De Giacomo and Vardi, IJCAI 2013, define it)"
    description: The run ends at the location (it holds at the last instant).
    holes: [{name: l, kind: region}]
    template: "F ({l} & last)"
    english: "{At l} when the run ends, at its last instant."
    office: {l: e}
    examples:
      holes: {l: e}
      satisfy: [[[e]], [[], [d5], [e]], [[e], [e]]]
      violate: [[], [[e], []], [[e], [d5]]]

  - name: return_to
    category: ends
    source: "PsALM visit followed by Declare end (F l1 & ... & F ln & F (home & last)): visit, then come back and end the run there"
    description: Visit every location of the list (in any order), then come back to home and end the run there.
    holes: [{name: l, kind: region, list: true}, {name: home, kind: region}]
    template: "[l each &: F {l}] & F ({home} & last)"
    english: "{Visit l and}{l many:, in any order}, then come back to {home} and end the run there."
    office: {l: [d5, d7], home: e}
    examples:
      holes: {l: [d5, d7], home: e}
      satisfy: [[[e], [d5], [d7], [e]], [[d7], [d5], [e]]]
      violate: [[[e], [d5], [d7]], [[d5], [e]], [[d5], [d7], [e], [d5]]]

  - name: patrol
    category: ends
    source: "PsALM sequenced patrolling (G F (l1 & F (l2 & ... F ln)), an infinite-trace form: on a finite run ended by an empty end it is false) made finite: the sequenced visit of the list k times over"
    description: Visit each location of the list, in order, and do that round k times (k from 1 to 9; each visit at the same instant as the one before it, or later).
    holes: [{name: l, kind: region, list: true, min: 2}, {name: k, kind: number}]
    template: "[l chain k: F ({l} & @); F {l}]"
    english: "{Visit l then}, {k} rounds in a row."
    recognise: false
    states: "l * k + 1"
    office: {l: [d5, g], k: 2}
    examples:
      holes: {l: [a, b], k: 2}
      satisfy: [[[a], [b], [a], [b]], [[a], [c], [b], [b], [a], [b]]]
      violate: [[[a], [b]], [[a], [b], [b], [a]], [[b], [a], [b]]]

not_adapted:
  - name: patrolling
    source: PsALM patrolling, strict/fair patrolling
    formula: "G F l1 & ... & G F ln"
    why: >-
      On a finite trace, G F l only says that l holds at the last instant, not that the robot keeps
      coming back (on a run ended by an empty end it is false). Use patrol (the round k times over),
      visit (every location at least once) or sequenced_visit / ordered_visit for one round in order.
  - name: sequenced_patrolling
    source: PsALM sequenced / ordered patrolling
    formula: "G F (l1 & F (l2 & ... F ln))"
    why: >-
      The same: a finite trace ends, so "forever again" has no finite-trace meaning. patrol makes the
      sequenced visit k times over; one round is sequenced_visit.
