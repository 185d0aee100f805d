; scaleplan household domain: AI2-THOR at the level of SMART-LLM / LaMMA-P / Scale-Plan skills.
; Written for this project; docs/household-domain.md explains every predicate and action.
;
; Fragment: typed STRIPS + negative preconditions + equality (no conditional effects, no quantifiers).
; Where AI2-THOR has a conditional rule, the domain splits the action (openobject / openobject-off) or
; models the automatic effect as a bookkeeping action (heat, cook, chill, wash, fill, brew) that the
; simulator performs by itself: scaleplan.domains.household.to_step returns None for those.
;
; Object names are generic items; what an item is (its AI2-THOR type) is the fluent (kind ?o ?k), so
; placement, slicing and cooking rules are type-level facts over kinds and the problem stays linear in
; the number of objects.
(define (domain household)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types robot item kind massclass)

  (:predicates
    ; --- robots: skills (A_i), lifting capacity -------------------------------------------------
    (can-gotoobject ?r - robot) (can-pickupobject ?r - robot) (can-putobject ?r - robot)
    (can-openobject ?r - robot) (can-closeobject ?r - robot) (can-switchon ?r - robot)
    (can-switchoff ?r - robot) (can-sliceobject ?r - robot) (can-cleanobject ?r - robot)
    (can-breakobject ?r - robot) (can-throwobject ?r - robot) (can-drophandobject ?r - robot)
    (can-pushobject ?r - robot) (can-pullobject ?r - robot)
    (lifts ?r - robot ?c - massclass)                     ; r alone may lift objects of mass class c
    (lifts-together ?r1 - robot ?r2 - robot ?c - massclass) ; r1 and r2 together may (r1 before r2 by name);
                                                          ; only for classes no robot of the team lifts alone
    (mass-class ?o - item ?c - massclass)
    ; --- static object capabilities ----------------------------------------------------------------
    (pickupable ?o - item) (receptacle ?o - item) (openable ?o - item) (must-open ?o - item)
    (destination ?p - item)   ; a receptacle PutObject may use: fixed ones, and portable ones the task names
    (interlocked ?o - item)   ; a Microwave: closed to switch on, off to open
    (toggleable ?o - item) (sliceable ?o - item) (breakable ?o - item) (movable ?o - item)
    (fillable ?o - item) (slicer ?o - item) (basin ?o - item) (floor ?o - item)
    (heat-source ?o - item)   ; heats what is in it while switched on (Microwave, Toaster, CoffeeMachine)
    (cold-source ?o - item)   ; chills what is in it (Fridge)
    (brewer ?o - item)        ; fills a Mug in it while on (CoffeeMachine)
    (faucet-serves ?f - item ?b - item)   ; running faucet f washes and fills what lies in basin b
    (knob-for ?k - item ?b - item)        ; StoveKnob k switches StoveBurner b
    (single-slot ?o - item)               ; takes one object at a time (StoveBurner, Toaster, holders, ...)
    ; --- type-level facts -------------------------------------------------------------------------
    (kind ?o - item ?k - kind)            ; fluent: slicing turns kind-bread into kind-breadsliced
    (fits ?k - kind ?kr - kind)           ; an item of kind k may be put on/in one of kind kr
    (slices-into ?k - kind ?ks - kind)
    (cooks ?ka - kind ?k - kind)          ; appliance kind ka cooks items of kind k
    ; --- fluents --------------------------------------------------------------------------------
    (at ?r - robot ?o - item)             ; r has gone to o (never deleted: see the docs)
    (handempty ?r - robot)
    (holding ?r - robot ?o - item)
    (held ?o - item)                      ; some robot holds o
    (joint ?o - item)                     ; two robots hold o together
    (in ?o - item ?p - item)              ; o is directly on/in p
    (opened ?o - item)
    (shut ?o - item)                      ; a must-open receptacle that is closed
    (door-open ?o - item)                 ; an interlocked appliance that is open
    (toggled ?o - item)
    (sliced ?o - item) (broken ?o - item) (dirty ?o - item) (cleaned ?o - item) (filled ?o - item)
    (cooked ?o - item) (hot ?o - item) (cold ?o - item) (moved ?o - item)
    (occupied ?o - item)                  ; a single-slot receptacle that holds something
  )

  ; ============================== navigation ==============================
  (:action gotoobject   ; repeatable: the pipeline moves each robot's GoToObject next to where it is needed
    :parameters (?r - robot ?o - item)
    :precondition (can-gotoobject ?r)
    :effect (at ?r ?o))

  ; ============================== holding ==============================
  ; An object inside a closed receptacle cannot be reached, directly or nested (on a Plate in a closed
  ; Cabinet): each action on an object in a portable receptacle (-nested) names what that one is in, ?outer,
  ; which must not be closed. The plain actions are for objects in fixed receptacles.
  (:action pickupobject
    :parameters (?r - robot ?o - item ?from - item ?c - massclass)
    :precondition (and (can-pickupobject ?r) (at ?r ?o) (handempty ?r) (pickupable ?o)
                       (in ?o ?from) (not (shut ?from)) (not (pickupable ?from))
                       (mass-class ?o ?c) (lifts ?r ?c))
    :effect (and (holding ?r ?o) (held ?o) (not (handempty ?r)) (not (in ?o ?from)) (not (occupied ?from))))

  (:action pickupobject-nested
    :parameters (?r - robot ?o - item ?from - item ?c - massclass ?outer - item)
    :precondition (and (can-pickupobject ?r) (at ?r ?o) (handempty ?r) (pickupable ?o)
                       (in ?o ?from) (not (shut ?from)) (pickupable ?from) (receptacle ?from) (in ?from ?outer) (not (shut ?outer))
                       (mass-class ?o ?c) (lifts ?r ?c))
    :effect (and (holding ?r ?o) (held ?o) (not (handempty ?r)) (not (in ?o ?from)) (not (occupied ?from))))

  (:action pickupobject-together
    :parameters (?r1 - robot ?r2 - robot ?o - item ?from - item ?c - massclass)
    :precondition (and (not (= ?r1 ?r2)) (can-pickupobject ?r1) (can-pickupobject ?r2)
                       (at ?r1 ?o) (at ?r2 ?o) (handempty ?r1) (handempty ?r2) (pickupable ?o)
                       (in ?o ?from) (not (shut ?from)) (not (pickupable ?from))
                       (mass-class ?o ?c) (lifts-together ?r1 ?r2 ?c))
    :effect (and (holding ?r1 ?o) (holding ?r2 ?o) (held ?o) (joint ?o)
                 (not (handempty ?r1)) (not (handempty ?r2)) (not (in ?o ?from)) (not (occupied ?from))))

  (:action pickupobject-together-nested
    :parameters (?r1 - robot ?r2 - robot ?o - item ?from - item ?c - massclass ?outer - item)
    :precondition (and (not (= ?r1 ?r2)) (can-pickupobject ?r1) (can-pickupobject ?r2)
                       (at ?r1 ?o) (at ?r2 ?o) (handempty ?r1) (handempty ?r2) (pickupable ?o)
                       (in ?o ?from) (not (shut ?from)) (pickupable ?from) (receptacle ?from) (in ?from ?outer) (not (shut ?outer))
                       (mass-class ?o ?c) (lifts-together ?r1 ?r2 ?c))
    :effect (and (holding ?r1 ?o) (holding ?r2 ?o) (held ?o) (joint ?o)
                 (not (handempty ?r1)) (not (handempty ?r2)) (not (in ?o ?from)) (not (occupied ?from))))

  (:action putobject
    :parameters (?r - robot ?o - item ?p - item ?k - kind ?kp - kind)
    :precondition (and (can-putobject ?r) (at ?r ?p) (holding ?r ?o) (not (joint ?o))
                       (receptacle ?p) (destination ?p) (not (= ?o ?p)) (not (shut ?p)) (not (pickupable ?p))
                       (not (single-slot ?p))
                       (kind ?o ?k) (kind ?p ?kp) (fits ?k ?kp))
    :effect (and (in ?o ?p) (handempty ?r) (not (holding ?r ?o)) (not (held ?o))))

  (:action putobject-nested   ; onto a portable receptacle (a Plate), which lies in ?outer
    :parameters (?r - robot ?o - item ?p - item ?k - kind ?kp - kind ?outer - item)
    :precondition (and (can-putobject ?r) (at ?r ?p) (holding ?r ?o) (not (joint ?o))
                       (receptacle ?p) (destination ?p) (not (= ?o ?p)) (not (shut ?p)) (pickupable ?p)
                       (in ?p ?outer) (not (shut ?outer)) (not (single-slot ?p))
                       (kind ?o ?k) (kind ?p ?kp) (fits ?k ?kp))
    :effect (and (in ?o ?p) (handempty ?r) (not (holding ?r ?o)) (not (held ?o))))

  (:action putobject-together
    :parameters (?r1 - robot ?r2 - robot ?o - item ?p - item ?k - kind ?kp - kind)
    :precondition (and (not (= ?r1 ?r2)) (can-putobject ?r1) (can-putobject ?r2) (at ?r1 ?p) (at ?r2 ?p)
                       (holding ?r1 ?o) (holding ?r2 ?o) (joint ?o)
                       (receptacle ?p) (destination ?p) (not (= ?o ?p)) (not (shut ?p)) (not (pickupable ?p))
                       (not (single-slot ?p))
                       (kind ?o ?k) (kind ?p ?kp) (fits ?k ?kp))
    :effect (and (in ?o ?p) (handempty ?r1) (handempty ?r2) (not (holding ?r1 ?o)) (not (holding ?r2 ?o))
                 (not (held ?o)) (not (joint ?o))))

  (:action putobject-together-nested
    :parameters (?r1 - robot ?r2 - robot ?o - item ?p - item ?k - kind ?kp - kind ?outer - item)
    :precondition (and (not (= ?r1 ?r2)) (can-putobject ?r1) (can-putobject ?r2) (at ?r1 ?p) (at ?r2 ?p)
                       (holding ?r1 ?o) (holding ?r2 ?o) (joint ?o)
                       (receptacle ?p) (destination ?p) (not (= ?o ?p)) (not (shut ?p)) (pickupable ?p)
                       (in ?p ?outer) (not (shut ?outer)) (not (single-slot ?p))
                       (kind ?o ?k) (kind ?p ?kp) (fits ?k ?kp))
    :effect (and (in ?o ?p) (handempty ?r1) (handempty ?r2) (not (holding ?r1 ?o)) (not (holding ?r2 ?o))
                 (not (held ?o)) (not (joint ?o))))

  (:action drophandobject   ; never an instrument: a knife goes back on a surface, not to the floor
    :parameters (?r - robot ?o - item ?f - item)
    :precondition (and (can-drophandobject ?r) (holding ?r ?o) (not (joint ?o)) (floor ?f) (not (slicer ?o)))
    :effect (and (in ?o ?f) (handempty ?r) (not (holding ?r ?o)) (not (held ?o))))

  (:action throwobject
    :parameters (?r - robot ?o - item ?f - item)
    :precondition (and (can-throwobject ?r) (holding ?r ?o) (not (joint ?o)) (floor ?f) (not (slicer ?o)))
    :effect (and (in ?o ?f) (handempty ?r) (not (holding ?r ?o)) (not (held ?o))))

  ; ============================== single-slot receptacles ==============================
  ; A StoveBurner, Toaster, CoffeeMachine or holder takes one object: AI2-THOR refuses a second
  ; ("No valid positions to place object found"). Putting into one needs it free and fills it;
  ; picking its object up frees it (the pickup actions delete (occupied ?from)).
  (:action putobject-slot
    :parameters (?r - robot ?o - item ?p - item ?k - kind ?kp - kind)
    :precondition (and (can-putobject ?r) (at ?r ?p) (holding ?r ?o) (not (joint ?o))
                       (receptacle ?p) (destination ?p) (not (= ?o ?p)) (not (held ?p)) (single-slot ?p)
                       (not (occupied ?p))
                       (kind ?o ?k) (kind ?p ?kp) (fits ?k ?kp))
    :effect (and (in ?o ?p) (occupied ?p) (handempty ?r) (not (holding ?r ?o)) (not (held ?o))))

  (:action putobject-together-slot
    :parameters (?r1 - robot ?r2 - robot ?o - item ?p - item ?k - kind ?kp - kind)
    :precondition (and (not (= ?r1 ?r2)) (can-putobject ?r1) (can-putobject ?r2) (at ?r1 ?p) (at ?r2 ?p)
                       (holding ?r1 ?o) (holding ?r2 ?o) (joint ?o)
                       (receptacle ?p) (destination ?p) (not (= ?o ?p)) (not (held ?p)) (single-slot ?p)
                       (not (occupied ?p))
                       (kind ?o ?k) (kind ?p ?kp) (fits ?k ?kp))
    :effect (and (in ?o ?p) (occupied ?p) (handempty ?r1) (handempty ?r2) (not (holding ?r1 ?o))
                 (not (holding ?r2 ?o)) (not (held ?o)) (not (joint ?o))))

  ; ============================== opening ==============================
  (:action openobject
    :parameters (?r - robot ?o - item)
    :precondition (and (can-openobject ?r) (at ?r ?o) (openable ?o) (not (interlocked ?o))
                       (not (opened ?o)) (not (broken ?o)))
    :effect (and (opened ?o) (not (shut ?o))))

  (:action openobject-off   ; a Microwave opens only while off
    :parameters (?r - robot ?o - item)
    :precondition (and (can-openobject ?r) (at ?r ?o) (openable ?o) (interlocked ?o)
                       (not (opened ?o)) (not (toggled ?o)))
    :effect (and (opened ?o) (door-open ?o) (not (shut ?o))))

  (:action closeobject
    :parameters (?r - robot ?o - item)
    :precondition (and (can-closeobject ?r) (at ?r ?o) (openable ?o) (not (must-open ?o)) (opened ?o))
    :effect (not (opened ?o)))

  (:action closeobject-container   ; a receptacle that takes objects only while open
    :parameters (?r - robot ?o - item)
    :precondition (and (can-closeobject ?r) (at ?r ?o) (openable ?o) (must-open ?o) (opened ?o))
    :effect (and (shut ?o) (not (opened ?o)) (not (door-open ?o))))

  ; ============================== switching ==============================
  (:action switchon
    :parameters (?r - robot ?o - item)
    :precondition (and (can-switchon ?r) (at ?r ?o) (toggleable ?o) (not (toggled ?o))
                       (not (door-open ?o)) (not (broken ?o)))
    :effect (toggled ?o))

  (:action switchoff
    :parameters (?r - robot ?o - item)
    :precondition (and (can-switchoff ?r) (at ?r ?o) (toggleable ?o) (toggled ?o))
    :effect (not (toggled ?o)))

  ; ============================== changing objects ==============================
  (:action sliceobject
    :parameters (?r - robot ?o - item ?knife - item ?k - kind ?ks - kind ?on - item)
    :precondition (and (can-sliceobject ?r) (at ?r ?o) (holding ?r ?knife) (slicer ?knife)
                       (not (joint ?knife)) (sliceable ?o) (not (sliced ?o))
                       (in ?o ?on) (not (shut ?on)) (not (pickupable ?on))
                       (kind ?o ?k) (slices-into ?k ?ks))
    :effect (and (sliced ?o) (kind ?o ?ks) (not (kind ?o ?k))))

  (:action sliceobject-nested   ; on a portable receptacle, which lies in ?outer
    :parameters (?r - robot ?o - item ?knife - item ?k - kind ?ks - kind ?on - item ?outer - item)
    :precondition (and (can-sliceobject ?r) (at ?r ?o) (holding ?r ?knife) (slicer ?knife)
                       (not (joint ?knife)) (sliceable ?o) (not (sliced ?o))
                       (in ?o ?on) (not (shut ?on)) (pickupable ?on) (receptacle ?on) (in ?on ?outer)
                       (not (shut ?outer))
                       (kind ?o ?k) (slices-into ?k ?ks))
    :effect (and (sliced ?o) (kind ?o ?ks) (not (kind ?o ?k))))

  (:action cleanobject   ; AI2-THOR's CleanObject refuses an object that is not dirty: wash those in a basin
    :parameters (?r - robot ?o - item)
    :precondition (and (can-cleanobject ?r) (at ?r ?o) (not (held ?o)) (dirty ?o))
    :effect (and (cleaned ?o) (not (dirty ?o))))

  (:action cleanobject-held   ; the executor puts the held object into the basin and runs the faucet
    :parameters (?r - robot ?o - item ?b - item)
    :precondition (and (can-cleanobject ?r) (at ?r ?b) (holding ?r ?o) (not (joint ?o)) (basin ?b)
                       (not (held ?b)))
    :effect (and (cleaned ?o) (not (dirty ?o)) (in ?o ?b) (handempty ?r) (not (holding ?r ?o)) (not (held ?o))))

  (:action breakobject
    :parameters (?r - robot ?o - item)
    :precondition (and (can-breakobject ?r) (at ?r ?o) (breakable ?o) (not (broken ?o)))
    :effect (and (broken ?o) (not (toggled ?o))))

  (:action pushobject
    :parameters (?r - robot ?o - item)
    :precondition (and (can-pushobject ?r) (at ?r ?o) (movable ?o) (not (held ?o)))
    :effect (moved ?o))

  (:action pullobject
    :parameters (?r - robot ?o - item)
    :precondition (and (can-pullobject ?r) (at ?r ?o) (movable ?o) (not (held ?o)))
    :effect (moved ?o))

  ; ============================== bookkeeping (the simulator does these by itself) ==============================
  (:action heat
    :parameters (?o - item ?a - item)
    :precondition (and (in ?o ?a) (heat-source ?a) (toggled ?a))
    :effect (and (hot ?o) (not (cold ?o))))

  (:action cook
    :parameters (?o - item ?a - item ?k - kind ?ka - kind)
    :precondition (and (in ?o ?a) (heat-source ?a) (toggled ?a) (kind ?o ?k) (kind ?a ?ka) (cooks ?ka ?k))
    :effect (and (cooked ?o) (hot ?o) (not (cold ?o))))

  (:action heat-on-stove
    :parameters (?o - item ?b - item ?knob - item)
    :precondition (and (in ?o ?b) (knob-for ?knob ?b) (toggled ?knob))
    :effect (and (hot ?o) (not (cold ?o))))

  (:action heat-in-pan
    :parameters (?o - item ?pan - item ?b - item ?knob - item)
    :precondition (and (in ?o ?pan) (in ?pan ?b) (knob-for ?knob ?b) (toggled ?knob))
    :effect (and (hot ?o) (not (cold ?o))))

  (:action cook-in-pan
    :parameters (?o - item ?pan - item ?b - item ?knob - item ?k - kind ?kb - kind)
    :precondition (and (in ?o ?pan) (in ?pan ?b) (knob-for ?knob ?b) (toggled ?knob)
                       (kind ?o ?k) (kind ?b ?kb) (cooks ?kb ?k))
    :effect (and (cooked ?o) (hot ?o) (not (cold ?o))))

  (:action chill
    :parameters (?o - item ?f - item)
    :precondition (and (in ?o ?f) (cold-source ?f))
    :effect (and (cold ?o) (not (hot ?o))))

  (:action wash
    :parameters (?o - item ?b - item ?f - item)
    :precondition (and (in ?o ?b) (basin ?b) (faucet-serves ?f ?b) (toggled ?f))
    :effect (and (cleaned ?o) (not (dirty ?o))))

  (:action fill
    :parameters (?o - item ?b - item ?f - item)
    :precondition (and (in ?o ?b) (fillable ?o) (basin ?b) (faucet-serves ?f ?b) (toggled ?f))
    :effect (filled ?o))

  (:action brew
    :parameters (?o - item ?a - item)
    :precondition (and (in ?o ?a) (brewer ?a) (toggled ?a) (fillable ?o))
    :effect (and (filled ?o) (hot ?o) (not (cold ?o))))
)
