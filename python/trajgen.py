"""Solve trajgen scenarios from Python (standard library only: ctypes).

    import trajgen
    solver = trajgen.Solver("problems/ascent_n30.json")      # runs `trajgen library SPEC`
    trajectory = solver.solve(scenario_dict, cost_passes=8)  # formats.md Trajectory, as a dict
    trajgen.write_trajectory(trajectory, "out/trajectory.json")

Nothing is compiled by hand: `trajgen library SPEC --json` builds the spec's
runtime as a shared library (the same cached object `trajgen solve` loads) and
says where it is; this module loads it with ctypes, declares the C structs of
runtime/tg_types.h and runtime/tg_runtime.h, and refuses to run unless every
size and offset agrees with the library's own table (tg_abi_layout). The
workspace is the caller-owned memory of <name>_solve_with, as many bytes as
<name>_workspace_size() reports.

A scenario is a dict shaped like the Scenario of formats.md (what json.load
gives for a scenario file). It is checked field by field (missing, unknown,
wrong type, not finite, outside its range: ScenarioError naming the field,
e.g. "start.v: 13 is outside the spec's state_bounds.v [8, 12]"), then by the
runtime's own <name>_check_input, which has the last word. A moving obstacle's
speed, heading and path angle become its velocity vector through the runtime's
tg_obstacle_velocity, bit for bit the host's conversion.

solve() returns the dict `trajgen solve` writes as its Trajectory JSON: the
same fields ("status", "iterations", "solve_time_s", "cost", "points" with the
13 numbers of each point, "qp_iterations", "max_violation", and the runtime's
flown-path check "flown", "flown_min_h", "flown_repairs") and the same
values (a non-finite number is None, as the CLI writes null). A status other
than "feasible" is returned, not raised, as the CLI writes the file too.

Also a command: python3 trajgen.py SPEC SCENARIO [-o TRAJECTORY] [--trajgen PATH]
[--cost-passes K] [--max-iterations K] [--qp-budget K]; exit 0 feasible,
1 another status, 2 bad input.
"""

import ctypes
import difflib
import json
import math
import numbers
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time

__all__ = [
    "TrajgenError", "ScenarioError", "SettingsError", "SpecError", "LibraryError",
    "Solver", "solve", "find_trajgen", "write_trajectory",
]


# --- errors ---------------------------------------------------------------

class TrajgenError(Exception):
    """Base of every error this module raises."""


class ScenarioError(TrajgenError, ValueError):
    """A scenario the runtime would refuse; .field is the JSON path
    ("obstacles[2].semi_axes[1]"), .reason what is wrong with it."""

    def __init__(self, field, reason):
        super().__init__(f"{field}: {reason}")
        self.field = field
        self.reason = reason


class SettingsError(TrajgenError, ValueError):
    """A keyword setting outside its range; .field names the keyword."""

    def __init__(self, field, reason):
        super().__init__(f"{field}: {reason}")
        self.field = field
        self.reason = reason


class SpecError(TrajgenError, ValueError):
    """A spec trajgen refuses; .field ("vehicle.mass") and .reason are those
    of trajgen's message, .path the spec file."""

    def __init__(self, path, field, reason):
        super().__init__(f"{path}: {field}: {reason}")
        self.path = path
        self.field = field
        self.reason = reason


class LibraryError(TrajgenError, RuntimeError):
    """trajgen not found or failing, or a library that does not match these
    declarations (sizes, offsets, symbols)."""


# --- the C declarations (runtime/tg_types.h, runtime/tg_runtime.h) ---------

class Obstacle(ctypes.Structure):
    _fields_ = [("center", ctypes.c_double * 3), ("semi_axes", ctypes.c_double * 3),
                ("exponents", ctypes.c_double * 3), ("velocity", ctypes.c_double * 3)]


class Scenario(ctypes.Structure):
    _fields_ = [("start", ctypes.c_double * 6), ("goal", ctypes.c_double * 3),
                ("reference", ctypes.c_double * 2), ("n_obstacles", ctypes.c_int),
                ("obstacles", ctypes.POINTER(Obstacle))]


POINT_FIELDS = ("t", "x", "y", "z", "v", "gamma", "psi", "a", "omega_gamma", "omega_psi",
                "thrust", "bank", "alpha")


# tg_solve_info.flown_status (runtime/tg_runtime.h, TG_FLOWN_*), the CLI's words.
FLOWN_WORDS = {0: "unchecked", 1: "clear", 2: "near", 3: "enters", 4: "broke_down"}


class Point(ctypes.Structure):
    _fields_ = [(name, ctypes.c_double) for name in POINT_FIELDS]


class SolveInfo(ctypes.Structure):
    _fields_ = [("status", ctypes.c_int), ("iterations", ctypes.c_int),
                ("qp_iterations", ctypes.c_int), ("cost", ctypes.c_double),
                ("max_violation", ctypes.c_double), ("flown_min_h", ctypes.c_double),
                ("flown_status", ctypes.c_int), ("flown_repairs", ctypes.c_int)]


class ScpSettings(ctypes.Structure):
    _fields_ = [("max_iterations", ctypes.c_int), ("trust_radius", ctypes.c_double),
                ("trust_radius_min", ctypes.c_double), ("trust_radius_max", ctypes.c_double),
                ("penalty", ctypes.c_double), ("feasibility_tolerance", ctypes.c_double),
                ("optimality_tolerance", ctypes.c_double), ("proximal", ctypes.c_double),
                ("clearance_margin", ctypes.c_double), ("second_order_correction", ctypes.c_int),
                ("qp_max_iterations", ctypes.c_int), ("cost_passes", ctypes.c_int),
                ("qp_iteration_budget", ctypes.c_int)]


class AbiField(ctypes.Structure):
    _fields_ = [("type", ctypes.c_char_p), ("field", ctypes.c_char_p),
                ("offset", ctypes.c_size_t), ("size", ctypes.c_size_t)]


C_STRUCTS = {"tg_obstacle": Obstacle, "tg_scenario": Scenario, "tg_point": Point,
             "tg_solve_info": SolveInfo, "tg_scp_settings": ScpSettings, "tg_abi_field": AbiField}

STATUS_FEASIBLE = 0
STATUS_BAD_INPUT = 4

# The limits of docs/spec.md ("Scenario"; generator/spec/scenario.hpp,
# runtime/tg_scp.c); the runtime's check has the last word.
_PI = 3.141592653589793
_HALF_PI = 1.5707963267948966
_MAX_OBSTACLES = 1000
_MIN_SEMI_AXIS, _MAX_SEMI_AXIS = 1e-3, 1e6
_MAX_CENTER = 1e6
_MAX_EXPONENT = 100.0
_MAX_SPEED = 1e3
_MAX_REFERENCE = 1e6

# The command line's settings (generator/cli/solve_scenario.cpp): keyword,
# tg_scp_settings member, range.
_SETTINGS = (("cost_passes", "cost_passes", 0, 8),
             ("max_iterations", "max_iterations", 1, 1000),
             ("qp_budget", "qp_iteration_budget", 0, 100000))


# --- finding trajgen and its library --------------------------------------

def find_trajgen(trajgen=None):
    """The trajgen executable: the argument, else $TRAJGEN, else `trajgen`
    on PATH, else build/trajgen of this source tree ($TRAJGEN_BUILD_DIR, else
    build, as scripts/run.sh). Raises LibraryError if none is executable."""
    tried = []
    candidates = []
    if trajgen:
        candidates.append(("the trajgen argument", str(trajgen)))
    elif os.environ.get("TRAJGEN"):
        candidates.append(("$TRAJGEN", os.environ["TRAJGEN"]))
    else:
        on_path = shutil.which("trajgen")
        if on_path:
            candidates.append(("PATH", on_path))
        tried.append("trajgen on PATH")
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        build = os.environ.get("TRAJGEN_BUILD_DIR", "build")
        candidates.append(("this source tree", os.path.join(root, build, "trajgen")))
    for origin, path in candidates:
        if os.path.isfile(path) and os.access(path, os.X_OK):
            return path
        tried.append(f"{path} ({origin})")
    raise LibraryError("trajgen not found: tried " + ", ".join(tried) +
                       "; pass trajgen=PATH, set $TRAJGEN, or build it (scripts/run.sh)")


def library_info(spec, trajgen=None):
    """Runs `trajgen library SPEC --json`: {"library", "name", "points",
    "obstacle_capacity", "workspace_bytes"}; builds the library on first use."""
    exe = find_trajgen(trajgen)
    try:
        done = subprocess.run([exe, "library", os.fspath(spec), "--json"], stdin=subprocess.DEVNULL,
                              capture_output=True, text=True, check=False)
    except OSError as e:
        raise LibraryError(f"{exe}: cannot be run: {e}") from e
    if done.returncode != 0:
        why = done.stderr.strip() or f"exited with status {done.returncode}"
        # "trajgen library: <spec>: <field>: <reason>" is a refused spec (docs/spec.md, "Errors").
        prefix = f"trajgen library: {os.fspath(spec)}: "
        last = why.splitlines()[-1]
        if last.startswith(prefix) and ": " in last[len(prefix):]:
            field, reason = last[len(prefix):].split(": ", 1)
            raise SpecError(os.fspath(spec), field, reason)
        raise LibraryError(why)
    try:
        info = json.loads(done.stdout)
        for key in ("library", "name", "points", "obstacle_capacity", "workspace_bytes"):
            info[key]
    except (ValueError, KeyError, TypeError) as e:
        raise LibraryError(f"{exe} library: unexpected output ({e}): {done.stdout[:200]!r}") from e
    return info


def _check_abi(lib, path):
    """Compares every declared struct with the library's tg_abi_layout table."""
    try:
        layout = lib.tg_abi_layout
    except AttributeError as e:
        raise LibraryError(f"{path}: has no tg_abi_layout (built by an older trajgen?)") from e
    layout.argtypes = [ctypes.POINTER(ctypes.c_int)]
    layout.restype = ctypes.POINTER(AbiField)
    count = ctypes.c_int(0)
    rows = layout(ctypes.byref(count))
    if not rows or not 0 < count.value < 10000:
        raise LibraryError(f"{path}: tg_abi_layout returned no table")
    theirs = {}
    for i in range(count.value):
        row = rows[i]
        type_name = row.type.decode() if row.type else "?"
        fields = theirs.setdefault(type_name, {"size": None, "fields": []})
        if row.field is None:
            fields["size"] = row.size
        else:
            fields["fields"].append((row.field.decode(), row.offset, row.size))
    problems = []
    for type_name, cls in C_STRUCTS.items():
        if type_name not in theirs:
            problems.append(f"{type_name} is not in the library's table")
            continue
        t = theirs[type_name]
        if t["size"] != ctypes.sizeof(cls):
            problems.append(f"sizeof({type_name}) is {t['size']} in C, {ctypes.sizeof(cls)} here")
        ours = [(name, getattr(cls, name).offset, getattr(cls, name).size) for name, _ in cls._fields_]
        if ours != t["fields"]:
            problems.append(f"{type_name} fields (name, offset, size) are {t['fields']} in C, {ours} here")
    for type_name in theirs:
        if type_name not in C_STRUCTS:
            problems.append(f"the library has {type_name}, unknown here")
    if problems:
        raise LibraryError(f"{path}: the C structs differ from python/trajgen.py's declarations "
                           "(a trajgen and a trajgen.py of different versions?): " + "; ".join(problems))


# --- scenario dict -> C ---------------------------------------------------

def _show(x):
    """A number as the CLI's messages print it (13, not 13.0)."""
    if isinstance(x, float) and math.isfinite(x) and x == int(x) and abs(x) < 1e16:
        return str(int(x))
    return repr(x)


def _kind(v):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "a boolean"
    if isinstance(v, str):
        return "a string"
    if isinstance(v, dict):
        return "an object"
    if isinstance(v, (list, tuple)):
        return "an array"
    if isinstance(v, numbers.Number):
        return "a number"
    return f"a {type(v).__name__}"


def _object(value, path, required, optional=()):
    """value as a dict holding exactly the required fields (and perhaps the
    optional ones); unknown fields are reported first, as the CLI does."""
    if not isinstance(value, dict):
        raise ScenarioError(path or "(top level)", f"must be an object, not {_kind(value)}")
    known = tuple(required) + tuple(optional)
    for key in value:
        if key not in known:
            close = difflib.get_close_matches(str(key), known, n=1)
            hint = f' (did you mean "{close[0]}"?)' if close else ""
            raise ScenarioError(_join(path, str(key)), "unknown field" + hint)
    for key in required:
        if key not in value:
            raise ScenarioError(_join(path, key), "missing (required field)")
    return value


def _join(path, key):
    return f"{path}.{key}" if path else key


def _number(value, path):
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ScenarioError(path, f"must be a number, not {_kind(value)}")
    x = float(value)
    if not math.isfinite(x):
        raise ScenarioError(path, f"must be finite (got {_show(x)})")
    return x


def _triple(value, path):
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        got = f"{_kind(value)} of {len(value)}" if isinstance(value, (list, tuple)) else _kind(value)
        raise ScenarioError(path, f"must be an array of 3 numbers, not {got}")
    return [_number(v, f"{path}[{k}]") for k, v in enumerate(value)]


def _within(x, lo, hi, path):
    if not lo <= x <= hi:
        raise ScenarioError(path, f"must be within [{_show(lo)}, {_show(hi)}] (got {_show(x)})")


class _CScenario:
    """A tg_scenario with the obstacle array it points into (kept alive)."""

    def __init__(self, start, goal, reference, obstacles):
        self.obstacles = (Obstacle * max(len(obstacles), 1))(*obstacles)
        self.c = Scenario()
        self.c.start[:] = start
        self.c.goal[:] = goal
        self.c.reference[:] = reference
        self.c.n_obstacles = len(obstacles)
        self.c.obstacles = ctypes.cast(self.obstacles, ctypes.POINTER(Obstacle)) if obstacles else None
        self.obstacle_list = obstacles

    def only(self, k):
        """The same start, goal and reference with obstacle k alone."""
        return _CScenario(list(self.c.start), list(self.c.goal), list(self.c.reference),
                          [self.obstacle_list[k]])


# --- the solver -----------------------------------------------------------

class Solver:
    """The runtime of one spec, loaded. solve() is serialised by a lock (the
    workspace is this object's); use one Solver per thread to solve in
    parallel."""

    def __init__(self, spec, trajgen=None):
        self.spec_path = os.fspath(spec)
        info = library_info(self.spec_path, trajgen)
        self.library_path = info["library"]
        self.name = info["name"]
        try:
            with open(self.spec_path, encoding="utf-8") as f:
                self._bounds = json.load(f)["state_bounds"]
        except (OSError, ValueError, KeyError) as e:  # trajgen read it a moment ago
            raise LibraryError(f"{self.spec_path}: cannot read state_bounds: {e}") from e
        try:
            self._lib = ctypes.CDLL(self.library_path)
        except OSError as e:
            raise LibraryError(f"cannot load {self.library_path}: {e}") from e
        _check_abi(self._lib, self.library_path)

        def bind(symbol, restype, argtypes):
            try:
                fn = getattr(self._lib, symbol)
            except AttributeError as e:
                raise LibraryError(f"{self.library_path}: has no symbol {symbol}") from e
            fn.restype = restype
            fn.argtypes = argtypes
            return fn

        n = self.name
        self._points = bind(f"{n}_points", ctypes.c_int, [])
        self._capacity = bind(f"{n}_obstacle_capacity", ctypes.c_int, [])
        self._default_settings = bind(f"{n}_default_settings", None, [ctypes.POINTER(ScpSettings)])
        self._workspace_size = bind(f"{n}_workspace_size", ctypes.c_size_t, [])
        self._check_input = bind(f"{n}_check_input", ctypes.c_int,
                                 [ctypes.POINTER(Scenario), ctypes.POINTER(ScpSettings)])
        self._solve_with = bind(f"{n}_solve_with", ctypes.c_int,
                                [ctypes.c_void_p, ctypes.c_size_t, ctypes.POINTER(ScpSettings),
                                 ctypes.POINTER(Scenario), ctypes.POINTER(Point),
                                 ctypes.POINTER(SolveInfo), ctypes.c_void_p, ctypes.c_void_p])
        self._status_name = bind("tg_status_name", ctypes.c_char_p, [ctypes.c_int])
        self._velocity = bind("tg_obstacle_velocity", None,
                              [ctypes.c_double, ctypes.c_double, ctypes.c_double,
                               ctypes.POINTER(ctypes.c_double)])

        self.points = self._points()
        self.obstacle_capacity = self._capacity()
        self.workspace_bytes = self._workspace_size()
        if (self.points, self.obstacle_capacity, self.workspace_bytes) != (
                info["points"], info["obstacle_capacity"], info["workspace_bytes"]):
            raise LibraryError(f"{self.library_path}: reports N {self.points}, capacity "
                               f"{self.obstacle_capacity}, workspace {self.workspace_bytes} B; "
                               f"trajgen said {info['points']}, {info['obstacle_capacity']}, "
                               f"{info['workspace_bytes']}")
        # Caller-owned, aligned like a double (tg_runtime.h).
        self._workspace = (ctypes.c_double * (self.workspace_bytes // ctypes.sizeof(ctypes.c_double) + 1))()
        self._lock = threading.Lock()

    # settings

    def default_settings(self):
        """The spec's tg_scp_settings as a dict (what `trajgen solve` starts from)."""
        s = ScpSettings()
        self._default_settings(ctypes.byref(s))
        return {name: getattr(s, name) for name, _ in ScpSettings._fields_}

    def _settings(self, cost_passes, max_iterations, qp_budget):
        s = ScpSettings()
        self._default_settings(ctypes.byref(s))
        given = {"cost_passes": cost_passes, "max_iterations": max_iterations, "qp_budget": qp_budget}
        for keyword, member, lo, hi in _SETTINGS:
            value = given[keyword]
            if value is None:
                continue
            if isinstance(value, bool) or not isinstance(value, numbers.Integral):
                raise SettingsError(keyword, f"must be a whole number from {lo} to {hi}, not {_kind(value)}")
            if not lo <= value <= hi:
                raise SettingsError(keyword, f"must be a whole number from {lo} to {hi} (got {value})")
            setattr(s, member, int(value))
        return s

    # scenario

    def _scenario(self, scenario):
        """The dict as a tg_scenario, or ScenarioError naming the first bad field."""
        top = _object(scenario, "", ("start", "goal", "reference", "obstacles"))
        st = _object(top["start"], "start", ("x", "y", "z", "v", "gamma", "psi"))
        start = [_number(st[k], f"start.{k}") for k in ("x", "y", "z", "v", "gamma", "psi")]
        g = _object(top["goal"], "goal", ("x", "y", "z"))
        goal = [_number(g[k], f"goal.{k}") for k in ("x", "y", "z")]
        r = _object(top["reference"], "reference", ("y", "z"))
        reference = [_number(r[k], f"reference.{k}") for k in ("y", "z")]
        obstacles_in = top["obstacles"]
        if not isinstance(obstacles_in, (list, tuple)):
            raise ScenarioError("obstacles", f"must be an array, not {_kind(obstacles_in)}")

        # Rules on their own (docs/spec.md), in the CLI's order.
        if not start[3] > 0:
            raise ScenarioError("start.v", f"must be > 0 (got {_show(start[3])})")
        if not -_HALF_PI < start[4] < _HALF_PI:
            raise ScenarioError("start.gamma", f"must be within ({_show(-_HALF_PI)}, {_show(_HALF_PI)}), "
                                f"ends excluded (got {_show(start[4])})")
        _within(start[5], -_PI, _PI, "start.psi")
        if goal == start[:3]:
            raise ScenarioError("goal", "must differ from the start (segments of zero length)")
        _within(reference[0], -_MAX_REFERENCE, _MAX_REFERENCE, "reference.y")
        _within(reference[1], -_MAX_REFERENCE, _MAX_REFERENCE, "reference.z")
        if len(obstacles_in) > _MAX_OBSTACLES:
            raise ScenarioError("obstacles", f"{len(obstacles_in)} obstacles, more than the limit of "
                                f"{_MAX_OBSTACLES}")
        obstacles = []
        for k, o_in in enumerate(obstacles_in):
            path = f"obstacles[{k}]"
            o = _object(o_in, path, ("center", "semi_axes", "exponents"), ("velocity",))
            center = _triple(o["center"], f"{path}.center")
            semi_axes = _triple(o["semi_axes"], f"{path}.semi_axes")
            exponents = _triple(o["exponents"], f"{path}.exponents")
            velocity = [0.0, 0.0, 0.0]
            for i in range(3):
                _within(center[i], -_MAX_CENTER, _MAX_CENTER, f"{path}.center[{i}]")
            for i in range(3):
                _within(semi_axes[i], _MIN_SEMI_AXIS, _MAX_SEMI_AXIS, f"{path}.semi_axes[{i}]")
            for i in range(3):
                _within(exponents[i], 2.0, _MAX_EXPONENT, f"{path}.exponents[{i}]")
            if "velocity" in o:
                vp = f"{path}.velocity"
                vel = _object(o["velocity"], vp, ("speed", "heading", "path_angle"))
                speed = _number(vel["speed"], f"{vp}.speed")
                heading = _number(vel["heading"], f"{vp}.heading")
                path_angle = _number(vel["path_angle"], f"{vp}.path_angle")
                _within(speed, 0.0, _MAX_SPEED, f"{vp}.speed")
                _within(heading, -_PI, _PI, f"{vp}.heading")
                _within(path_angle, -_HALF_PI, _HALF_PI, f"{vp}.path_angle")
                v = (ctypes.c_double * 3)()
                self._velocity(speed, heading, path_angle, v)  # the host's conversion, bit for bit
                velocity = list(v)
            obstacles.append(Obstacle((ctypes.c_double * 3)(*center), (ctypes.c_double * 3)(*semi_axes),
                                      (ctypes.c_double * 3)(*exponents), (ctypes.c_double * 3)(*velocity)))

        # Rules against the spec.
        if len(obstacles) > self.obstacle_capacity:
            raise ScenarioError("obstacles", f"{len(obstacles)} obstacles, more than the obstacle_capacity "
                                f"{self.obstacle_capacity} of spec \"{self.name}\"")
        for path, value, bound in (("start.x", start[0], "x"), ("start.y", start[1], "y"),
                                   ("start.z", start[2], "z"), ("start.v", start[3], "v"),
                                   ("start.gamma", start[4], "gamma"), ("start.psi", start[5], "psi"),
                                   ("goal.x", goal[0], "x"), ("goal.y", goal[1], "y"),
                                   ("goal.z", goal[2], "z")):
            lo, hi = float(self._bounds[bound]["lo"]), float(self._bounds[bound]["hi"])
            if not lo <= value <= hi:
                raise ScenarioError(path, f"{_show(value)} is outside the spec's state_bounds.{bound} "
                                    f"[{_show(lo)}, {_show(hi)}]")
        return _CScenario(start, goal, reference, obstacles)

    def _check(self, c, settings):
        """The runtime's own input check; names the obstacle when it is one."""
        if self._check_input(ctypes.byref(c.c), ctypes.byref(settings)) == 0:
            return
        if self._check_input(ctypes.byref(c.c), None) == 0:
            raise SettingsError("settings", f"refused by {self.name}_check_input")
        for k in range(len(c.obstacle_list)):
            if self._check_input(ctypes.byref(c.only(k).c), None) != 0:
                raise ScenarioError(f"obstacles[{k}]", "the start (at t = 0) or the goal lies within this "
                                    f"obstacle's clearance (refused by {self.name}_check_input)")
        raise ScenarioError("(scenario)", f"refused by {self.name}_check_input")

    def check(self, scenario, *, cost_passes=None, max_iterations=None, qp_budget=None):
        """Raises ScenarioError or SettingsError if solve() would refuse these."""
        self._check(self._scenario(scenario), self._settings(cost_passes, max_iterations, qp_budget))

    def solve(self, scenario, *, cost_passes=None, max_iterations=None, qp_budget=None):
        """The trajectory for scenario, as the dict of `trajgen solve`'s JSON.

        Settings (None: the spec's default, as `trajgen solve` without the
        option): cost_passes 0..8 (default 8), max_iterations 1..1000 (QP
        solves in all; default the spec's scp.max_iterations), qp_budget
        0..100000 (interior-point iterations in all; default 0, no budget)."""
        settings = self._settings(cost_passes, max_iterations, qp_budget)
        c = self._scenario(scenario)
        self._check(c, settings)
        points = (Point * (self.points + 2))()
        info = SolveInfo()
        with self._lock:
            t0 = time.perf_counter()
            status = self._solve_with(self._workspace, self.workspace_bytes, ctypes.byref(settings),
                                      ctypes.byref(c.c), points, ctypes.byref(info), None, None)
            t1 = time.perf_counter()
        if status == STATUS_BAD_INPUT:  # the check above passed: should not happen
            raise ScenarioError("(scenario)", f"refused by {self.name}_solve_with")
        return {
            "status": self._status_name(status).decode(),
            "iterations": info.iterations,
            "solve_time_s": t1 - t0,
            "cost": _finite_or_none(info.cost),
            "points": [{name: _finite_or_none(getattr(p, name)) for name in POINT_FIELDS} for p in points],
            "qp_iterations": info.qp_iterations,
            "max_violation": _finite_or_none(info.max_violation),
            "flown": FLOWN_WORDS.get(info.flown_status, "unknown"),
            "flown_min_h": _finite_or_none(info.flown_min_h),
            "flown_repairs": info.flown_repairs,
        }


def _finite_or_none(x):
    return x if math.isfinite(x) else None


def solve(spec, scenario, *, trajgen=None, **settings):
    """One solve: Solver(spec, trajgen).solve(scenario, **settings)."""
    return Solver(spec, trajgen).solve(scenario, **settings)


def write_trajectory(trajectory, path):
    """Writes the dict as a Trajectory JSON file (what `trajgen check` reads),
    as the CLI does: keys sorted, 2-space indent, via a temporary renamed into
    place."""
    text = json.dumps(trajectory, indent=2, sort_keys=True, allow_nan=False) + "\n"
    folder = os.path.dirname(os.path.abspath(path))
    fd, temporary = tempfile.mkstemp(prefix=os.path.basename(path) + ".tmp.", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(temporary, path)
    except BaseException:
        try:
            os.unlink(temporary)
        except OSError:
            pass
        raise


def main(argv=None):
    import argparse
    parser = argparse.ArgumentParser(prog="trajgen.py", description="Solve a scenario through the "
                                     "runtime `trajgen library SPEC` builds (like `trajgen solve`).")
    parser.add_argument("spec")
    parser.add_argument("scenario")
    parser.add_argument("-o", dest="output", help="write the trajectory here (else stdout)")
    parser.add_argument("--trajgen", help="the trajgen executable (else $TRAJGEN, PATH, build/trajgen)")
    parser.add_argument("--cost-passes", type=int)
    parser.add_argument("--max-iterations", type=int)
    parser.add_argument("--qp-budget", type=int)
    a = parser.parse_args(argv)
    try:
        with open(a.scenario, encoding="utf-8") as f:
            scenario = json.load(f)
        trajectory = solve(a.spec, scenario, trajgen=a.trajgen, cost_passes=a.cost_passes,
                           max_iterations=a.max_iterations, qp_budget=a.qp_budget)
    except (OSError, ValueError, TrajgenError) as e:
        print(f"trajgen.py: {a.scenario + ': ' if isinstance(e, ScenarioError) else ''}{e}", file=sys.stderr)
        return 2
    if a.output:
        write_trajectory(trajectory, a.output)
    else:
        print(json.dumps(trajectory, indent=2, sort_keys=True, allow_nan=False))
    return 0 if trajectory["status"] == "feasible" else 1


if __name__ == "__main__":
    sys.exit(main())
