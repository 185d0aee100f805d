"""The household domain: it parses, the problem builder's output, names, goals, steps and words."""

from __future__ import annotations

from collections import Counter

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from domain_scenes import ONE_ROBOT, WEAK_AND_STRONG, WEAK_PAIR, kitchen
from scaleplan.domains import DOMAINS, load_domain
from scaleplan.domains.household import (
    ACTIONS,
    SKILL_OF,
    VIRTUAL_FLOOR,
    GroundAction,
    describe,
    goal_for,
    goal_from_entries,
    ground_terminal_action,
    mass_class_of,
    mass_thresholds,
    problem_from_scene,
    render,
    resolve_object,
    shared_objects,
    to_ground_action,
    to_step,
    to_steps,
    with_goal,
)
from scaleplan.errors import InputError, PDDLError, RobotError, UnknownObjectError
from scaleplan.pddl.model import Atom, Literal
from scaleplan.pddl.parse import parse_domain, parse_problem
from scaleplan.pddl.write import domain_to_pddl, problem_to_pddl
from scaleplan.robots import DEFAULT_TEAM, SKILLS, Robot
from scaleplan.schedule import Step
from scaleplan.task import GoalEntry, GoalState, TerminalAction
from scaleplan.world.clutter import add_clutter
from scaleplan.world.library import load_scene
from scaleplan.world.scene import Scene, SceneObject


def test_registry_names_parse_to_the_same_domain() -> None:
    assert set(DOMAINS) == {"household", "ai2thor"}
    assert load_domain("household") == load_domain("AI2THOR")
    assert load_domain(str(DOMAINS["household"])).name == "household"


def test_unknown_domain_name_is_a_pddl_error() -> None:
    with pytest.raises(PDDLError, match="built-in"):
        load_domain("no-such-domain")


def test_every_schema_has_a_skill_mapping_and_every_skill_a_schema() -> None:
    domain = load_domain("household")
    assert {a.name for a in domain.actions} == set(ACTIONS)
    assert {s for s in SKILL_OF.values() if s is not None} == set(SKILLS)
    for action in domain.actions:
        if SKILL_OF[action.name] is None:
            assert not any(p.type == "robot" for p in action.parameters), action.name
        else:
            skill = str(SKILL_OF[action.name])
            assert any(lit.atom.predicate == f"can-{skill.lower()}" for lit in action.preconditions), action.name


def test_domain_and_problem_round_trip_through_pddl_text() -> None:
    domain = load_domain("household")
    again = parse_domain(domain_to_pddl(domain))
    assert again == domain
    hp = problem_from_scene(kitchen(), DEFAULT_TEAM)
    again_problem = parse_problem(problem_to_pddl(hp.problem), domain)
    assert set(again_problem.objects) == set(hp.problem.objects)
    assert again_problem.init == hp.problem.init and again_problem.goal == hp.problem.goal


def test_names_are_numbered_by_sorted_id_within_type() -> None:
    hp = problem_from_scene(kitchen(), DEFAULT_TEAM)
    assert hp.object_ids["cabinet_1"] == "Cabinet|1" and hp.object_ids["cabinet_2"] == "Cabinet|2"
    assert hp.pddl_names["Fridge|1"] == "fridge_1"
    assert hp.object_ids["robot2"] == "robot2"
    assert hp.name_of("cabinet_2") == "Cabinet_2" and hp.name_of("fridge_1") == "Fridge"
    assert problem_from_scene(kitchen(), DEFAULT_TEAM) == hp


def test_initial_facts_follow_the_scene() -> None:
    init = problem_from_scene(kitchen(), DEFAULT_TEAM).problem.init
    expected = [
        ("in", "apple_1", "countertop_1"), ("in", "plunger_1", "floor_1"), ("shut", "fridge_1"),
        ("shut", "cabinet_1"), ("must-open", "microwave_1"), ("interlocked", "microwave_1"),
        ("toggled", "lightswitch_1"), ("dirty", "mug_1"), ("slicer", "knife_1"), ("basin", "sinkbasin_1"),
        ("faucet-serves", "faucet_1", "sinkbasin_1"), ("knob-for", "stoveknob_1", "stoveburner_1"),
        ("cold-source", "fridge_1"), ("heat-source", "microwave_1"), ("brewer", "coffeemachine_1"),
        ("kind", "apple_1", "kind-apple"), ("slices-into", "kind-bread", "kind-breadsliced"),
        ("fits", "kind-mug", "kind-coffeemachine"), ("fits", "kind-breadsliced", "kind-toaster"),
        ("cooks", "kind-toaster", "kind-breadsliced"), ("cooks", "kind-microwave", "kind-potato"),
        ("handempty", "robot3"), ("can-sliceobject", "robot1"), ("floor", "floor_1"),
    ]
    assert [f for f in expected if Atom(f[0], f[1:]) not in init] == []
    absent = [
        ("fits", "kind-apple", "kind-coffeemachine"), ("fits", "kind-bread", "kind-toaster"),
        ("fits", "kind-apple", "kind-stoveburner"), ("cooks", "kind-microwave", "kind-breadsliced"),
        ("can-sliceobject", "robot3"), ("opened", "fridge_1"), ("toggled", "faucet_1"),
    ]
    assert [f for f in absent if Atom(f[0], f[1:]) in init] == []


def test_force_action_selects_the_placement_rule() -> None:
    forced = problem_from_scene(kitchen(), DEFAULT_TEAM).problem.init
    strict = problem_from_scene(kitchen(), DEFAULT_TEAM, force_action=False).problem.init
    apple_on_bed = Atom("fits", ("kind-apple", "kind-bed"))
    assert apple_on_bed in forced and apple_on_bed not in strict
    assert Atom("fits", ("kind-apple", "kind-fridge")) in strict
    assert Atom("fits", ("kind-pot", "kind-stoveburner")) in strict


def test_initial_atoms_grow_linearly_with_objects() -> None:
    sizes = [len(problem_from_scene(kitchen(n), DEFAULT_TEAM).problem.init) for n in (0, 50, 100, 200)]
    per_object = (sizes[1] - sizes[0]) / 50
    assert per_object <= 8
    assert sizes[2] - sizes[1] == sizes[1] - sizes[0]
    assert sizes[3] - sizes[2] == 2 * (sizes[2] - sizes[1])


def test_mass_classes_encode_single_and_pair_capacities() -> None:
    hp = problem_from_scene(kitchen(), WEAK_PAIR)
    init = hp.problem.init
    pot_class = mass_class_of(3.0, (2.0, 4.0))
    assert Atom("mass-class", ("pot_1", pot_class)) in init
    assert Atom("lifts", ("robot1", pot_class)) not in init
    assert Atom("lifts-together", ("robot1", "robot2", pot_class)) in init
    assert Atom("lifts", ("robot1", "mass-1")) in init and Atom("lifts", ("robot1", "mass-any")) not in init
    unlimited = problem_from_scene(kitchen(), WEAK_AND_STRONG).problem.init
    assert Atom("lifts", ("strong", "mass-any")) in unlimited
    # every object of the kitchen is over 0.05 kg: no class is left for the weak robot, and no object needs a pair
    assert not [a for a in unlimited if a.predicate in ("lifts", "lifts-together") and "weak" in a.args]


def test_joint_lift_facts_only_for_classes_no_robot_lifts_alone() -> None:
    team = (Robot("r1", frozenset(SKILLS), mass_capacity=2.0), Robot("r2", frozenset(SKILLS), mass_capacity=2.0),
            Robot("r3", frozenset(SKILLS), mass_capacity=1.0))
    init = problem_from_scene(kitchen(), team).problem.init
    joint = {a for a in init if a.predicate == "lifts-together"}
    pot_class = next(a.args[1] for a in init if a.predicate == "mass-class" and a.args[0] == "pot_1")
    assert joint and {a.args[2] for a in joint} == {pot_class}  # the 3 kg pot; the lighter ones need no pair
    assert Atom("lifts-together", ("r1", "r2", pot_class)) in joint and Atom("lifts", ("r1", pot_class)) not in init
    with_strong = problem_from_scene(kitchen(), (*team, Robot("r4", frozenset(SKILLS)))).problem.init
    assert not [a for a in with_strong if a.predicate == "lifts-together"]


def test_mass_classes_come_from_distinct_capacities_not_from_every_pair() -> None:
    team = tuple(Robot(f"r{i}", frozenset(SKILLS), mass_capacity=1.0 + i % 3) for i in range(60))
    assert mass_thresholds(team) == (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)
    assert mass_thresholds(team[:2]) == (1.0, 2.0, 3.0)


def test_a_scene_without_floor_gets_a_virtual_drop_target() -> None:
    scene = Scene("s", "kitchen", (SceneObject("Apple|1", "Apple"),))
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    assert Atom("in", ("apple_1", VIRTUAL_FLOOR)) in hp.problem.init
    assert Atom("receptacle", (VIRTUAL_FLOOR,)) not in hp.problem.init


def test_robot_names_that_clash_with_objects_are_refused() -> None:
    with pytest.raises(RobotError, match="clashes"):
        problem_from_scene(kitchen(), (Robot("apple_1", frozenset(SKILLS)),))


def test_terminal_actions_resolve_types_to_first_instance_and_leave_the_robot_unbound() -> None:
    scene = kitchen()
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    put = ground_terminal_action(hp, scene, TerminalAction.parse("PutObject(Plunger, Cabinet)"))
    assert put == GroundAction("putobject", ("?r", "plunger_1", "cabinet_1", "kind-plunger", "kind-cabinet"))
    by_id = ground_terminal_action(hp, scene, TerminalAction("OpenObject", ("Cabinet|2",)))
    assert by_id == GroundAction("openobject", ("?r", "cabinet_2"))
    assert ground_terminal_action(hp, scene, TerminalAction.parse("OpenObject(Microwave)")).name == "openobject-off"
    assert ground_terminal_action(hp, scene, TerminalAction.parse("CloseObject(Fridge)")).name == \
        "closeobject-container"
    stove = ground_terminal_action(hp, scene, TerminalAction.parse("SwitchOn(StoveBurner)"))
    assert stove == GroundAction("switchon", ("?r", "stoveknob_1"))


def test_putting_slices_also_asks_for_slicing() -> None:
    scene = kitchen()
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    put = ground_terminal_action(hp, scene, TerminalAction.parse("PutObject(LettuceSliced, Plate)"))
    assert put.args[3] == "kind-lettucesliced"
    assert [str(g) for g in goal_for(hp, [put])] == ["(sliced lettuce_1)", "(in lettuce_1 plate_1)"]


def test_unknown_types_name_close_matches() -> None:
    scene = kitchen()
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    with pytest.raises(UnknownObjectError, match="Apple"):
        ground_terminal_action(hp, scene, TerminalAction.parse("PickupObject(Aple)"))
    with pytest.raises(InputError, match="unknown skill"):
        ground_terminal_action(hp, scene, TerminalAction.parse("Teleport(Apple)"))
    with pytest.raises(InputError, match="takes an object and a receptacle"):
        ground_terminal_action(hp, scene, TerminalAction.parse("PutObject(Apple)"))


def test_goal_for_later_actions_override_earlier_ones() -> None:
    hp = problem_from_scene(kitchen(), DEFAULT_TEAM)
    on = GroundAction("switchon", ("?r", "lightswitch_1"))
    off = GroundAction("switchoff", ("?r", "lightswitch_1"))
    assert goal_for(hp, [on, off]) == (Literal(Atom("toggled", ("lightswitch_1",)), False),)


def test_goal_entries_become_literals() -> None:
    scene = kitchen()
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    entries = [
        GoalEntry("Fridge", ("Apple",)),
        GoalEntry("Sink", ("Mug",)),
        GoalEntry("Plate", ("TomatoSliced",)),
        GoalEntry("StoveBurner", (), GoalState.ON),
        GoalEntry("LightSwitch", (), GoalState.OFF),
        GoalEntry("Potato", (), GoalState.COOKED),
        GoalEntry("Mug", (), GoalState.CLEANED),
        GoalEntry("Bread", (), GoalState.PICKED),
        GoalEntry("CounterTop", (), GoalState.EMPTY),
    ]
    goal = {str(g) for g in goal_from_entries(hp, scene, entries)}
    for literal in ("(in apple_1 fridge_1)", "(in mug_1 sinkbasin_1)", "(sliced tomato_1)",
                    "(in tomato_1 plate_1)", "(toggled stoveknob_1)", "(not (toggled lightswitch_1))",
                    "(cooked potato_1)", "(cleaned mug_1)", "(held bread_1)", "(not (in knife_1 countertop_1))"):
        assert literal in goal, literal
    assert "(not (in microwave_1 countertop_1))" not in goal  # not pickupable


def test_goal_entries_with_repeated_types_use_distinct_instances() -> None:
    scene = kitchen(extra_apples=2)
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    goal = goal_from_entries(hp, scene, [GoalEntry("Fridge", ("Apple", "Apple"))])
    assert {g.atom.args[0] for g in goal} == {"apple_1", "apple_2"}
    with pytest.raises(InputError, match="more Pot"):
        goal_from_entries(hp, scene, [GoalEntry("Fridge", ("Pot", "Pot"))])


def test_steps_use_scene_ids_and_skip_bookkeeping() -> None:
    hp = problem_from_scene(kitchen(), WEAK_PAIR)
    pick = GroundAction("pickupobject", ("robot1", "apple_1", "countertop_1", "mass-1"))
    assert to_step(hp, pick, 2) == Step(2, "robot1", "PickupObject", ("Apple|1",))
    assert to_step(hp, GroundAction("cook", ("potato_1", "microwave_1", "kind-potato", "kind-microwave")), 0) is None
    joint = GroundAction("pickupobject-together", ("robot1", "robot2", "pot_1", "countertop_1", "mass-2"))
    assert to_steps(hp, joint, 4) == (Step(4, "robot1", "PickupObject", ("Pot|1",)),
                                      Step(4, "robot2", "PickupObject", ("Pot|1",)))
    assert render(hp, joint) == "PickupObject(Pot)"
    assert render(hp, GroundAction("chill", ("apple_1", "fridge_1"))) == "chill(Apple, Fridge)"
    assert {"kind-apple", "mass-1", "floor_1"} <= shared_objects(hp)


def test_to_ground_action_reads_hidden_arguments_from_the_state() -> None:
    hp = problem_from_scene(kitchen(), ONE_ROBOT)
    assert to_ground_action(hp, Step(0, "robot1", "PickupObject", ("Apple|1",))) == \
        GroundAction("pickupobject", ("robot1", "apple_1", "countertop_1", "mass-any"))  # no capacity limit
    holding = hp.problem.init | {Atom("holding", ("robot1", "knife_1"))}
    assert to_ground_action(hp, Step(0, "robot1", "SliceObject", ("Tomato",)), holding) == \
        GroundAction("sliceobject", ("robot1", "tomato_1", "knife_1", "kind-tomato", "kind-tomatosliced",
                                    "countertop_1"))
    with pytest.raises(UnknownObjectError, match="robot9"):
        to_ground_action(hp, Step(0, "robot9", "GoToObject", ("Apple",)))


def test_describe_uses_scene_names() -> None:
    hp = problem_from_scene(kitchen(), DEFAULT_TEAM)
    assert describe(hp, Literal(Atom("shut", ("fridge_1",)))) == "Fridge is closed"
    assert describe(hp, Literal(Atom("at", ("robot1", "cabinet_2")), False)) == "robot1 is not at Cabinet_2"
    assert describe(hp, Literal(Atom("can-sliceobject", ("robot3",)), False)) == "robot3 lacks the skill SliceObject"
    state = frozenset({Atom("holding", ("robot2", "apple_1"))})
    assert describe(hp, Literal(Atom("handempty", ("robot2",)), False), state) == "robot2 is already holding Apple"
    assert describe(hp, Literal(Atom("fits", ("kind-apple", "kind-toaster")), False)) == \
        "a Apple cannot be put in/on a Toaster"


def test_resolve_object_maps_sink_to_its_basin_only_as_a_receptacle() -> None:
    scene = Scene("s", "kitchen", (SceneObject("Sink|1", "Sink"), SceneObject("SinkBasin|1", "SinkBasin",
                                                                               parent="Sink|1")))
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    assert resolve_object(hp, scene, "Sink", receptacle=True) == ("sinkbasin_1", False)
    assert resolve_object(hp, scene, "sink") == ("sink_1", False)


@settings(max_examples=40, deadline=None)
@given(n=st.integers(min_value=0, max_value=300), seed=st.integers(min_value=0, max_value=10_000))
def test_cluttered_builtin_scenes_give_one_kind_and_one_place_per_object(n: int, seed: int) -> None:
    scene = add_clutter(load_scene("kitchen"), n, seed)
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    init = hp.problem.init
    kinds = Counter(a.args[0] for a in init if a.predicate == "kind")
    places = Counter(a.args[0] for a in init if a.predicate == "in")
    items = [o.name for o in hp.problem.objects if o.type == "item"]
    assert all(kinds[i] == 1 for i in items)
    assert all(count == 1 for count in places.values())
    assert all(places[i] == 1 for i in items if Atom("pickupable", (i,)) in init)
    assert len(init) <= 12 * len(items) + 4000  # per-object facts plus type-level facts over the kinds present


def test_a_real_floor_plan_filters_plans_and_validates(data_dir: object) -> None:
    from scaleplan.graph.filtering import filter_problem
    from scaleplan.planners.registry import PLANNERS, PlanStatus
    from scaleplan.validator import validate_plan

    scene = load_scene("FloorPlan15")
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    terminal = [ground_terminal_action(hp, scene, t)
                for t in TerminalAction.parse_many("PutObject(Apple, Fridge); SwitchOff(LightSwitch)")]
    hp = with_goal(hp, goal_for(hp, terminal))
    domain = load_domain("household")
    filtered = filter_problem(domain, hp.problem, terminal)
    result = PLANNERS["builtin"].solve(filtered.domain, filtered.problem, timeout=30)
    assert result.status is PlanStatus.SOLVED, result.message
    assert validate_plan(domain, hp.problem, result.plan).valid
    names = [a.name for a in result.plan]
    if Atom("shut", (hp.pddl_names[scene.of_type("Fridge")[0].object_id],)) in hp.problem.init:
        assert names.index("openobject") < names.index("putobject")
