import json, copy, os, sys
# Regenerates the corpus: python3 tests/data/bad/make_corpus.py tests/data/bad
out = sys.argv[1]
os.makedirs(out, exist_ok=True)
BASE = {
 "format": "formation-designer-scenario", "version": 1, "name": "bad-input test",
 "robots": [{"x": 0.0, "y": 0.0, "theta": 0.0}, {"x": -0.3, "y": 0.9, "theta": 1.2},
            {"x": 0.4, "y": -0.5, "theta": -2.0}],
 "formation": [[0.0, 0.0], [-0.4, 0.3], [-0.4, -0.3]],
 "edges": [[1, 2], [1, 3], [2, 3]],
 "leader_velocity": {"x": "0.02", "y": "0.03*sin(0.05*t)"},
 "controller": {"law": "proposed", "kappa": 0.05, "k": 0.05, "vbar": 0.15, "step": 0.05},
 "collision_avoidance": {"enabled": False, "kappa_phi": 0.01, "radius": 0.3},
 "simulation": {"steps": 40}}

def dump(o):
    return json.dumps(o, indent=1) + "\n"

def emit(name, text, expected, exit_code=2):
    with open(os.path.join(out, name + ".json"), "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    with open(os.path.join(out, name + ".expected"), "w", encoding="utf-8") as f:
        f.write(expected + "\n")
        if exit_code != 2:
            f.write("exit %d\n" % exit_code)

def variant(name, expected, fn, exit_code=2):
    o = copy.deepcopy(BASE)
    r = fn(o)
    emit(name, r if isinstance(r, str) else dump(o), expected, exit_code)

def setp(path, value):
    def fn(o):
        cur = o
        for k in path[:-1]:
            cur = cur[k]
        cur[path[-1]] = value
    return fn

def delp(path):
    def fn(o):
        cur = o
        for k in path[:-1]:
            cur = cur[k]
        del cur[path[-1]]
    return fn

good = dump(BASE)
# --- malformed JSON / not a scenario / version
emit("json_truncated", good[: len(good) // 2], "malformed JSON")
emit("json_trailing_comma", good.replace('"steps": 40', '"steps": 40,'), "malformed JSON")
emit("json_empty", "", "malformed JSON")
emit("json_comment", "// scenario\n" + good, "malformed JSON")
emit("json_bad_utf8", good.replace("bad-input test", "bad \udcff test".encode("utf-8", "surrogateescape").decode("latin-1")), "malformed JSON")
with open(os.path.join(out, "json_bad_utf8.json"), "wb") as f:
    f.write(good.replace("bad-input test", "bad XX test").encode().replace(b"XX", b"\xff\xfe"))
emit("json_binary", "\x00\x01\x02PK\x03\x04", "malformed JSON")
emit("json_two_documents", good + good, "malformed JSON")
emit("json_robot_no_key", good.replace('{\n   "x": -0.3,', '{\n   1,', 1), "robots[1]: malformed JSON")
emit("not_scenario_array", "[1, 2, 3]\n", "not a scenario")
emit("not_scenario_number", "42\n", "not a scenario")
variant("not_scenario_other_format", 'format: not a scenario file: "geojson"', setp(["format"], "geojson"))
variant("not_scenario_no_format", "format: missing key", delp(["format"]))
variant("format_not_string", "format: expected a string", setp(["format"], 1))
variant("version_newer", "version: version 3 is newer than this program reads", setp(["version"], 3))
variant("version_zero", "version: must be 1 or 2", setp(["version"], 0))
variant("version_string", "version: expected an integer, got a string", setp(["version"], "1"))
variant("version_missing", "version: missing key", delp(["version"]))
variant("name_missing", "name: missing key", delp(["name"]))
variant("name_number", "name: expected a string, got an integer", setp(["name"], 7))
# --- robots
variant("robots_missing", "robots: missing key", delp(["robots"]))
variant("robots_empty", "robots: needs at least one robot", lambda o: o.update(robots=[], formation=[], edges=[]))
variant("robots_object", "robots: expected an array, got an object", setp(["robots"], {"x": 0}))
variant("robot_not_object", "robots[1]: expected an object, got an array", setp(["robots", 1], [0, 0, 0]))
variant("robot_theta_string", "robots[1].theta: expected a number, got a string", setp(["robots", 1, "theta"], "1.2"))
variant("robot_y_null", "robots[2].y: expected a number, got a null", setp(["robots", 2, "y"], None))
variant("robot_x_bool", "robots[0].x: expected a number, got a boolean", setp(["robots", 0, "x"], True))
variant("robot_y_missing", "robots[2].y: missing key", delp(["robots", 2, "y"]))
variant("robot_x_huge", "robots[1].x: magnitude 1e+300 exceeds the limit", setp(["robots", 1, "x"], 1e300))
emit("robot_x_overflow", good.replace('"x": 0.4', '"x": 1e400'), "robots[2].x: must be a finite number")
emit("robot_theta_neg_overflow", good.replace('"theta": 1.2', '"theta": -2e999'), "robots[1].theta: must be a finite number")
# --- formation
variant("formation_short", "formation: has 2 entries but there are 3 robots", lambda o: o["formation"].pop())
variant("formation_long", "formation: has 4 entries but there are 3 robots", lambda o: o["formation"].append([1, 1]))
variant("formation_pair_three", "formation[1]: expected [x, y] (2 numbers), got 3 values", setp(["formation", 1], [1, 2, 3]))
variant("formation_not_number", "formation[2][0]: expected a number, got a string", setp(["formation", 2, 0], "x"))
variant("formation_huge", "formation[2][1]: magnitude", setp(["formation", 2, 1], -5e12))
# --- edges
variant("edge_unknown_robot", "edges[2]: robot 9 does not exist (robots are 1..3)", setp(["edges", 2], [2, 9]))
variant("edge_robot_zero", "edges[0]: robot 0 does not exist", setp(["edges", 0], [0, 2]))
variant("edge_negative", "edges[1]: robot -3 does not exist", setp(["edges", 1], [1, -3]))
variant("edge_self_loop", "edges[2]: self-loop on robot 3", setp(["edges", 2], [3, 3]))
variant("edge_triple", "edges[1]: expected [j, i] (robot i observes robot j), got 3 values", setp(["edges", 1], [1, 2, 3]))
variant("edge_fraction", "edges[0][1]: expected an integer, got 1.5", setp(["edges", 0], [1, 1.5]))
variant("edge_string", "edges[0][0]: expected an integer, got a string", setp(["edges", 0], ["1", 2]))
emit("edge_uint64", good.replace("[\n   2,\n   3\n  ]", "[\n   2,\n   18446744073709551615\n  ]"), "edges[2][1]: integer is too large")
variant("edges_not_array", "edges: expected an array, got a string", setp(["edges"], "1->2"))
variant("edge_duplicate", "edges[3]: duplicate edge [1, 2] counts once", lambda o: o["edges"].append([1, 2]), 0)
variant("edge_into_leader", "edges[3]: edge 3 -> 1 into the leader has no effect (the leader follows d_1(t)", lambda o: o["edges"].append([3, 1]), 0)
# --- leader velocity / expressions
variant("expr_syntax", "leader_velocity.x: ", setp(["leader_velocity", "x"], "0.02*(1+"))
variant("expr_unknown_name", "leader_velocity.y: ", setp(["leader_velocity", "y"], "0.03*sin(omega*t)"))
variant("expr_unknown_function", "leader_velocity.x: ", setp(["leader_velocity", "x"], "frobnicate(t)"))
variant("expr_div_zero", "leader_velocity.x: expression '0.1/(t-7)' is not finite at t = 7", setp(["leader_velocity", "x"], "0.1/(t-7)"))
variant("expr_sqrt_negative", "leader_velocity.y: expression 'sqrt(12-t)' is not finite at t = 13", setp(["leader_velocity", "y"], "sqrt(12-t)"))
variant("expr_overflow", "leader_velocity.x: expression 'exp(t*30)' is not finite at t = 24", setp(["leader_velocity", "x"], "exp(t*30)"))
variant("expr_log_zero", "leader_velocity.y: expression 'ln(t)' is not finite at t = 0", setp(["leader_velocity", "y"], "ln(t)"))
variant("expr_empty", "leader_velocity.x: expression is empty", setp(["leader_velocity", "x"], "  "))
variant("expr_two_values", "leader_velocity.y: expression '1,2' gives 2 values", setp(["leader_velocity", "y"], "1,2"))
variant("expr_not_string", "leader_velocity.x: expected a string, got a number", setp(["leader_velocity", "x"], 0.02))
variant("expr_too_long", "leader_velocity.x: expression is longer than", setp(["leader_velocity", "x"], "+".join(["t"] * 6000)))
variant("expr_assignment", "leader_velocity.x: ", setp(["leader_velocity", "x"], "t=3"))
variant("leader_velocity_missing_y", "leader_velocity.y: missing key", delp(["leader_velocity", "y"]))
# --- controller
variant("law_unknown", 'controller.law: unknown law "pid"', setp(["controller", "law"], "pid"))
variant("controller_array", "controller: expected an object, got an array", setp(["controller"], [1]))
variant("kappa_zero", "controller.kappa: must be a finite number > 0, got 0", setp(["controller", "kappa"], 0))
variant("k_negative", "controller.k: must be a finite number > 0, got -0.1", setp(["controller", "k"], -0.1))
variant("vbar_zero", "controller.vbar: must be a finite number > 0, got 0", setp(["controller", "vbar"], 0.0))
variant("step_negative", "controller.step: must be a finite number > 0, got -0.05", setp(["controller", "step"], -0.05))
variant("step_missing", "controller.step: missing key", delp(["controller", "step"]))
variant("rotation_odd", "controller.rotation_divisions: must be an even integer in 2..1024, got 5",
        lambda o: (o.update(version=2), o["controller"].update(rotation_divisions=5)))
variant("rotation_huge", "controller.rotation_divisions: must be an even integer in 2..1024, got 2048",
        lambda o: (o.update(version=2), o["controller"].update(rotation_divisions=2048)))
variant("rotation_float", "controller.rotation_divisions: expected an integer",
        lambda o: (o.update(version=2), o["controller"].update(rotation_divisions=8.5)))
variant("rotation_in_version_1", 'controller.rotation_divisions: 8 needs "version": 2',
        lambda o: o["controller"].update(rotation_divisions=8))
variant("vbar_huge", "controller.vbar: value 1e+200 exceeds the limit", setp(["controller", "vbar"], 1e200))
variant("avoidance_enabled_string", "collision_avoidance.enabled: expected true or false, got a string", setp(["collision_avoidance", "enabled"], "yes"))
variant("avoidance_radius_zero", "collision_avoidance.radius: must be a finite number > 0", setp(["collision_avoidance", "radius"], 0))
variant("avoidance_kappa_phi_negative", "collision_avoidance.kappa_phi: must be a finite number > 0", setp(["collision_avoidance", "kappa_phi"], -1))
# --- horizon
variant("steps_zero", "simulation.steps: must be an integer in 1..1000000, got 0", setp(["simulation", "steps"], 0))
variant("steps_too_many", "simulation.steps: must be an integer in 1..1000000, got 10000000", setp(["simulation", "steps"], 10000000))
variant("steps_fraction", "simulation.steps: expected an integer, got 12.5", setp(["simulation", "steps"], 12.5))
variant("steps_missing", "simulation.steps: missing key", delp(["simulation", "steps"]))
variant("simulation_missing", "simulation: missing key", delp(["simulation"]))
# --- warnings only (exit 0)
variant("unknown_keys", "warning: ", lambda o: (o.update(colour="red"), o["robots"][0].update(z=1), o["controller"].update(gain=2)), 0)
# --- numerical faults: the run either completes with finite numbers or stops with an error
variant("num_kappa_far_above_kappa_max", "controller.kappa: 1e+06 >= 1: (C2) cannot hold", setp(["controller", "kappa"], 1e6), 0)
variant("num_k_huge_existing", "", lambda o: o["controller"].update(law="existing", k=1e9), 0)
variant("num_vbar_and_step_huge", "", lambda o: o["controller"].update(vbar=1e9, step=1e9), 0)
variant("num_vbar_tiny_step_huge", "", lambda o: o["controller"].update(vbar=1e-300, step=1e9), 0)
variant("num_positions_at_limit", "", lambda o: o["robots"].__setitem__(1, {"x": 1e9, "y": -1e9, "theta": 1e9}), 0)
variant("num_same_point_avoidance", "robots[2]: starts at the same point as robot 2",
        lambda o: (o["robots"].__setitem__(2, dict(o["robots"][1])), o["collision_avoidance"].update(enabled=True)))
variant("num_near_point_avoidance", "", lambda o: (o["robots"].__setitem__(2, {"x": 1e-120, "y": 0.0, "theta": 0.0}),
        o["collision_avoidance"].update(enabled=True, kappa_phi=1e9, radius=1e9)), 0)
variant("num_same_point_no_avoidance", "", lambda o: o["robots"].__setitem__(2, dict(o["robots"][1])), 0)
variant("num_expr_huge_values", "", setp(["leader_velocity", "x"], "1e300*sin(t)"), 0)
variant("num_expr_nan_late", "leader_velocity.y: expression 'sqrt(30.5-t)' is not finite at t = 31", setp(["leader_velocity", "y"], "sqrt(30.5-t)"))
# --- caps (Limits in core/include/formation/scenario.h)
def many(n, avoidance=False, steps=1000000):
    def fn(o):
        o["robots"] = [{"x": float(i % 100), "y": float(i // 100), "theta": 0.0} for i in range(n)]
        o["formation"] = [[float(i % 100), float(i // 100)] for i in range(n)]
        o["edges"] = [[1, i + 1] for i in range(1, n)]
        o["simulation"]["steps"] = steps
        o["collision_avoidance"]["enabled"] = avoidance
        return json.dumps(o, separators=(",", ":")) + "\n"
    return fn
variant("cap_robots_times_steps", "simulation.steps: robots x steps = 201000000 exceeds the limit of 200000000", many(201))
variant("cap_avoidance_pairs", "collision_avoidance.enabled: robots^2 x steps = 150000000000 exceeds the limit", many(1000, True, 150000))
variant("cap_expression_work", "leader_velocity.x: expression of 999 characters over 200000 steps is too costly",
        lambda o: (o["leader_velocity"].update(x="+".join(["sin(t)"] * 142) + "+0.001"), o["simulation"].update(steps=200000)))
variant("cap_nesting", "nesting deeper than 64 levels", lambda o: dump(o)[:-2] + ', "deep": ' + "[" * 100 + "]" * 100 + "}\n")
# --- found by fuzzing: a NUL in a key or an expression cut the message short
emit("key_nul_malformed", good.replace('"format"', '"\\u0000" "format"', 1), '\\u0000: malformed JSON')
variant("key_nul_unknown", '\\u0000bad: unknown key (ignored)', lambda o: o.update({"\u0000bad": 1}), 0)
variant("expr_nul", "in '0.02\\x00'", setp(["leader_velocity", "x"], "0.02\u0000"))
variant("law_control_chars", 'controller.law: unknown law "pro\\u000aposed"', setp(["controller", "law"], "pro\nposed"))
