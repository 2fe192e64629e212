"""goalcom's SUMO bridge: one `Session` per SUMO run, holding the backend module and the run's
subscriptions. The calls the co-simulation makes each step are batched so that one Rust ->
Python crossing serves a whole step. The same code drives libsumo (in process) and traci (a
sumo or sumo-gui process on a loopback port): both expose one API.

Every result is a dict whose keys are the field names of the Rust struct it becomes
(`#[derive(FromPyObject)]` with `from_item_all` in src/sumo/runtime.rs and bridge.rs).

Compiled once by src/sumo/runtime.rs (`Runtime::open`); never imported by anything else.
"""

import contextlib
import importlib
import io
import math
import os
import socket
import subprocess
import time


# The junction rule (Session._junction_gap): vehicles within JUNCTION_NEAR m of the EV are
# asked for their conflicts, JUNCTION_LOOK m plus 4 s of their speed ahead.
# The EV stops JUNCTION_GAP m before a conflict area, JUNCTION_KEEP m for a car that has
# entered its conflicting junction lane (SUMO's distances to the area are a step's move off
# at most: they come from the approach data of the step's start).
JUNCTION_NEAR = 80.0
JUNCTION_LOOK = 10.0
JUNCTION_GAP = 1.0
JUNCTION_KEEP = 3.0

# The occupancy rule (Session._occupancy_gap): two internal lanes' conflict area is where each
# one's centre line comes within half the two lanes' widths of the other's (sampled every
# AREA_STEP m); a body AREA_MARGIN m short of it counts as in it. The watchdog
# (Session._watch) releases a cycle of controlled vehicles that have stood WATCHDOG s, each
# yielding to the next.
AREA_STEP = 0.25
AREA_MARGIN = 0.5
# A car standing in a conflict area, waiting for the EV, is passed if its body keeps this
# far (m) off the band the EV's body sweeps (Session._waits_beside).
BESIDE_GAP = 0.5
# A vehicle waiting at an internal junction stops SPLIT_GAP m before the lane after it.
SPLIT_GAP = 0.1
WATCHDOG = 3.0
# A vehicle enters a junction's conflict areas only with room for its body beyond the last one
# before its leader, counting where the leader will be BOX_LOOK s on (Session._room_after).
BOX_LOOK = 2.0
# Gap acceptance (Session._holder): a vehicle that may enter a conflict area in this step waits
# for SUMO's moving vehicles that reach it before it has left it, looked for up to ENTER_REACH
# m back along the lanes leading to it.
ENTER_REACH = 150.0


def segment_distance(x, y, a, b):
    """Distance (m) from (x, y) to the segment a–b."""
    (ax, ay), (bx, by) = a, b
    dx, dy = bx - ax, by - ay
    n = dx * dx + dy * dy
    t = 0.0 if n == 0.0 else max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / n))
    return math.hypot(x - ax - t * dx, y - ay - t * dy)


def body_distance(x, y, front, angle, length, width):
    """Distance (m) from (x, y) to a vehicle's body: the rectangle `length` long behind its
    front bumper's centre `front`, `width` wide, heading `angle` (SUMO's degrees: 0 north,
    clockwise); 0 inside."""
    h = math.radians(angle)
    ux, uy = math.sin(h), math.cos(h)
    dx, dy = x - front[0], y - front[1]
    along, side = dx * ux + dy * uy, dx * uy - dy * ux
    ahead = along if along > 0.0 else max(-length - along, 0.0)
    return math.hypot(ahead, max(abs(side) - 0.5 * width, 0.0))


def near_stretch(p, q, reach):
    """The stretch of polyline p closer than `reach` to polyline q: (first, last) as fractions
    of p's length, sampled every AREA_STEP m; None if none."""
    total = sum(math.dist(a, b) for a, b in zip(p, p[1:]))
    hits, s = [], 0.0
    for a, b in zip(p, p[1:]):
        seg = math.dist(a, b)
        n = max(1, math.ceil(seg / AREA_STEP))
        for k in range(n + 1):
            x, y = a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n
            if min(segment_distance(x, y, c, d) for c, d in zip(q, q[1:])) < reach:
                hits.append(s + seg * k / n)
        s += seg
    if not hits or total == 0.0:
        return None
    return min(hits) / total, max(hits) / total


# Lane changes (Session._edge_lanes): a change starts LC_ENTRY m after the EV's body is on its
# edge (after its front at departure), the next one LC_GAP m after it, and each ends LC_END m
# before its lane's end at the latest (never inside a junction).
LC_ENTRY = 1.0
LC_GAP = 1.0
LC_END = 1.0
# A lane change waits for a vehicle behind on the target lane or on the lanes leading into it
# up to LC_BEHIND m before its start (Session._change_clear).
LC_BEHIND = 100.0


def _arc(shape):
    """Arc length at each point of a shape."""
    out, acc = [0.0], 0.0
    for (x0, y0), (x1, y1) in zip(shape, shape[1:]):
        acc += math.hypot(x1 - x0, y1 - y0)
        out.append(acc)
    return out


def _point(shape, length, pos):
    """The point `pos` m along a lane of `length` m with this shape (SUMO's lane positions
    are scaled onto the shape when the two lengths differ)."""
    arc = _arc(shape)
    at = min(max(pos * arc[-1] / length, 0.0), arc[-1]) if length > 0 else 0.0
    for k in range(1, len(shape)):
        if arc[k] >= at:
            t = (at - arc[k - 1]) / (arc[k] - arc[k - 1]) if arc[k] > arc[k - 1] else 0.0
            (x0, y0), (x1, y1) = shape[k - 1], shape[k]
            return (x0 + t * (x1 - x0), y0 + t * (y1 - y0))
    return shape[-1]


def _cut(shape, length, a, b):
    """The part of a lane's shape from `a` to `b` m along it (b None: to its end); the whole
    shape, unchanged, from 0 to the end."""
    if a <= 0 and b is None:
        return shape
    arc = _arc(shape)
    scale = arc[-1] / length if length > 0 else 1.0
    lo = max(a * scale, 0.0)
    hi = arc[-1] if b is None else min(max(b * scale, lo), arc[-1])
    first = shape[0] if a <= 0 else _point(shape, length, a)
    last = shape[-1] if b is None else _point(shape, length, b)
    inner = [p for p, s in zip(shape, arc) if lo < s < hi]
    return [first] + inner + [last]


# traci: SUMO's TraCI port. The port is one the OS has free on 127.0.0.1; goalcom connects to
# 127.0.0.1 only, and only once its own SUMO child is the one listening on the port (Linux:
# /proc), so a port taken in between by another program (or another SUMO) is never talked to:
# SUMO then quits ("Address already in use") and the next port is tried, up to PORT_TRIES.
# GOALCOM_TRACI_PORTS=P1,P2,... are tried first (tests/traci_port.rs hands it a taken port).
PORT_TRIES = 10
PORTS_ENV = "GOALCOM_TRACI_PORTS"


def loopback_port():
    """A TCP port free on 127.0.0.1 now (the OS's pick)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def candidate_ports():
    """The ports to try, in order: GOALCOM_TRACI_PORTS, then free loopback ports."""
    for p in os.environ.get(PORTS_ENV, "").split(","):
        if p.strip():
            yield int(p)
    while True:
        yield loopback_port()


def listening_inodes(port):
    """The inodes of the TCP sockets listening on `port`, or None without /proc/net/tcp."""
    found, seen = set(), False
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        try:
            with open(table) as f:
                lines = f.read().splitlines()[1:]
        except OSError:
            continue
        seen = True
        for line in lines:
            fields = line.split()
            # local address "0100007F:1F90" (hex port), state 0A = LISTEN, inode
            if fields[3] == "0A" and int(fields[1].rsplit(":", 1)[1], 16) == port:
                found.add(fields[9])
    return found if seen else None


def family(pid):
    """`pid` and its descendants (the venv's `sumo` is a wrapper that runs the real binary as
    its child), from every process's parent in /proc/<pid>/stat."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                stat = f.read()
        except OSError:
            continue
        # "pid (comm) state ppid ...": comm may hold spaces and parentheses
        ppid = int(stat[stat.rindex(")") + 2:].split()[1])
        children.setdefault(ppid, []).append(int(entry))
    found, todo = [], [pid]
    while todo:
        p = todo.pop()
        found.append(p)
        todo.extend(children.get(p, []))
    return found


def owns_socket(pid, inodes):
    """Whether process `pid` or one of its descendants has one of the sockets `inodes` open."""
    for p in family(pid):
        try:
            fds = os.listdir("/proc/%d/fd" % p)
        except OSError:
            continue
        for fd in fds:
            try:
                link = os.readlink("/proc/%d/fd/%s" % (p, fd))
            except OSError:
                continue
            if link.startswith("socket:[") and link[8:-1] in inodes:
                return True
    return False


def wait_listening(proc, port):
    """Waits until `proc` listens on `port` (True) or ends (False). Without /proc: True at
    once (traci's connect then retries until SUMO listens)."""
    while proc.poll() is None:
        inodes = listening_inodes(port)
        if inodes is None or (inodes and owns_socket(proc.pid, inodes)):
            return True
        time.sleep(0.02)
    return False


def port_was_taken(argv):
    """Whether SUMO's --error-log (in argv) says its port was in use."""
    if "--error-log" not in argv:
        return False
    try:
        with open(argv[argv.index("--error-log") + 1]) as f:
            return "Address already in use" in f.read()
    except (OSError, IndexError):
        return False


# The network facts a run never changes, asked of SUMO once per run and argument list
# (`_Network`): the lanes' and edges' getters that only read the network.
STATIC = {
    "lane": ("getIDList", "getLength", "getShape", "getWidth", "getInternalFoes", "getAllowed",
             "getDisallowed", "getEdgeID", "getChangePermissions"),
    "edge": ("getLaneNumber",),
}
# The getters whose answers only a SUMO step changes, asked once per step and argument list
# (`_network`): the links' states (signals switch in a step) and the vehicles of a lane's
# last step.
STEPWISE = {"lane": ("getLinks", "getLastStepVehicleIDs")}
_MISSING = object()


def _once(f):
    """f asked once per argument tuple (f's results are immutable tuples, strings, numbers)."""
    cache = {}

    def once(*a):
        r = cache.get(a, _MISSING)
        if r is _MISSING:
            r = cache[a] = f(*a)
        return r
    return once


class _Passing:
    """An object's attributes, each looked up once (`overrides` first)."""

    def __init__(self, inner, overrides):
        self._inner = inner
        self.__dict__.update(overrides)

    def __getattr__(self, attr):
        f = getattr(self._inner, attr)
        setattr(self, attr, f)
        return f


def _network(module):
    """libsumo (or traci) with the getters of STATIC asked once per run and those of STEPWISE
    once per step (SUMO's step, start, load and close begin a new one)."""
    clock = [0]

    def stepwise(f):
        cache, seen = {}, [0]

        def now(*a):
            if seen[0] != clock[0]:
                cache.clear()
                seen[0] = clock[0]
            r = cache.get(a, _MISSING)
            if r is _MISSING:
                r = cache[a] = f(*a)
            return r
        return now

    def ticking(f):
        def tick(*a, **k):
            clock[0] += 1
            return f(*a, **k)
        return tick

    domains = {}
    for name in set(STATIC) | set(STEPWISE):
        domain = getattr(module, name)
        over = {g: _once(getattr(domain, g)) for g in STATIC.get(name, ())}
        over.update({g: stepwise(getattr(domain, g)) for g in STEPWISE.get(name, ())})
        domains[name] = _Passing(domain, over)
    for name in ("simulationStep", "start", "init", "load", "close"):
        if hasattr(module, name):
            domains[name] = ticking(getattr(module, name))
    return _Passing(module, domains)


# Profiling (`goalcom bench sumo --profile`, src/sumo/profile.rs): src/sumo/runtime.rs sets
# PROFILE before it makes a Session; only then does the Session time anything (nothing is
# wrapped otherwise). Times are exclusive: a section's time leaves out the sections and the
# libsumo calls made inside it.
PROFILE = False
# The libsumo (traci) domains whose calls are timed one by one.
DOMAINS = ("vehicle", "lane", "person", "poi", "simulation", "trafficlight", "edge", "gui",
           "polygon", "junction", "route", "vehicletype")
# The Session methods the Rust side calls (crossings) and the inner ones timed as sections.
OUTER = ("start", "close", "version", "time", "end_time", "delta_t", "step", "cameras_found",
         "subscribe_cameras", "watch_vehicles", "fleet_setup", "fleet_take", "fleet_replan",
         "fleet_observe", "fleet_observe_all", "fleet_step", "gui_setup", "gui_paint", "gui_screenshot")
INNER = ("observe", "_persons", "_camera_persons", "_next_lanes", "_entering", "_person", "_footprint", "_ids", "_vehicles", "_positions", "_junction_gap", "_occupancy_gap",
         "_split_ahead", "_holder", "_lane_vehicles", "_junction_foes", "_watch", "_change_clear",
         "_upstream", "_leader_gap", "take_ev", "ev_route", "lateral_moves", "_teleported",
         "commit_change", "_crossing_state", "_entry_link", "_incoming")


class Profile:
    """Calls and exclusive seconds per name; `stack` holds, per open section, the time spent
    in what was timed inside it."""

    def __init__(self):
        self.totals, self.stack = {}, [0.0]

    def add(self, name, elapsed, inner):
        e = self.totals.setdefault(name, [0, 0.0])
        e[0] += 1
        e[1] += elapsed - inner
        self.stack[-1] += elapsed

    def section(self, name, f, outer=False):
        clock, stack = time.perf_counter, self.stack

        def timed(*a, **k):
            top = outer and len(stack) == 1
            stack.append(0.0)
            t0 = clock()
            try:
                return f(*a, **k)
            finally:
                elapsed = clock() - t0
                self.add(name, elapsed, stack.pop())
                if top:  # the whole Python side of one call from Rust
                    e = self.totals.setdefault("crossing.python", [0, 0.0])
                    e[0] += 1
                    e[1] += elapsed
        return timed

    def leaf(self, name, f):
        clock, stack, totals = time.perf_counter, self.stack, self.totals

        def timed(*a, **k):
            t0 = clock()
            try:
                return f(*a, **k)
            finally:
                elapsed = clock() - t0
                e = totals.setdefault(name, [0, 0.0])
                e[0] += 1
                e[1] += elapsed
                stack[-1] += elapsed
        return timed

    def overheads(self, n=20000):
        """Seconds a timed leaf call and a timed section add to the time of their caller (the
        calibration `goalcom bench sumo --profile` subtracts)."""
        probe = Profile()
        nothing = lambda: None
        leaf, sect = probe.leaf("l", nothing), probe.section("s", nothing)
        out = []
        for f in (nothing, leaf, sect):
            t0 = time.perf_counter()
            for _ in range(n):
                f()
            out.append((time.perf_counter() - t0) / n)
        return out[1] - out[0], out[2] - out[0]


class _TimedDomain:
    """A libsumo domain whose functions are timed (`libsumo.<domain>.<function>`)."""

    def __init__(self, domain, name, prof):
        self._domain, self._name, self._prof = domain, name, prof

    def __getattr__(self, attr):
        f = getattr(self._domain, attr)
        if callable(f):
            f = self._prof.leaf("libsumo.%s.%s" % (self._name, attr), f)
        setattr(self, attr, f)
        return f


class _TimedModule:
    """libsumo (or traci) with every call timed: `sumo.simulationStep`, `sumo.start`, ... for
    the module's own functions, `libsumo.<domain>.<function>` for its domains'."""

    def __init__(self, module, prof):
        self._module, self._prof = module, prof

    def __getattr__(self, attr):
        f = getattr(self._module, attr)
        if attr in DOMAINS:
            f = _TimedDomain(f, attr, self._prof)
        elif callable(f) and not isinstance(f, type):
            f = self._prof.leaf("sumo." + attr, f)
        setattr(self, attr, f)
        return f


class Session:
    """One SUMO run. A fresh Session per start: nothing of an earlier run (cameras, the EV)
    survives into the next."""

    def __init__(self, module):
        """module: "libsumo" or "traci"."""
        self.S = _network(importlib.import_module(module))
        self.C = self.S.constants
        self.traci = module == "traci"
        C = self.C
        self.person_vars = [C.VAR_POSITION, C.VAR_SPEED, C.VAR_ANGLE, C.VAR_LANE_ID]
        # (a person's VAR_WIDTH in a context subscription comes back keyed by its vType id in
        # libsumo 1.28, so widths are asked once per person instead)
        self.widths = {}
        self.ev_vars = [C.VAR_POSITION, C.VAR_SPEED, C.VAR_ANGLE, C.VAR_LANE_ID]
        self.crossings = set()  # crossing lanes in conflict with the EV's path
        self.cameras = []  # POI ids with a context subscription, in camera order
        self.ev = None
        self.vehicle_zones = None  # (x, y, r) discs whose vehicles occlude (None: no occlusion)
        self.vehicle_sizes = {}  # vehicle id -> (length, width), asked once per vehicle
        self.fleet = {}  # fleets: controlled vehicle id -> (its crossings, its ped_signals)
        self.fleet_ids, self.fleet_type = set(), ""
        self.foes = (None, {})  # (time, vehicle id -> its getJunctionFoes), one step's cache
        self.positions = (None, {})  # (time, vehicle id -> (x, y)), one step's cache
        self.accels = {}  # vehicle id -> its vType's acceleration, asked once per vehicle
        self.lane_changes = {}  # controlled vehicle id -> its lane changes (Session.commit_change)
        self.late_changes = False  # plan lane changes at their last legal place (SUMO makes them)
        self.incoming = None  # lane -> the links that enter it (`_incoming`), once per run
        self.paths = {}  # controlled vehicle id -> its path's lanes and conflict areas
        self.areas = {}  # (internal lane, foe lane) -> their conflict area, once per pair
        self.edge_lanes = {}  # edge -> its lanes, asked once per edge
        self.on_lanes = (None, {})  # (time, lane -> its vehicles in lane coordinates)
        self.now = (None, {})  # (time, what the fleet's observations share: `_now`)
        self.crossing_signals = None  # crossing lane -> the signal of a link into it, once per run
        self.waits = {}  # controlled vehicle -> (the controlled vehicle it waits for, since, yields)
        self.flipped = set()  # (a, b): the watchdog let a go before b
        self.prof = None
        if PROFILE:
            self._profiled()

    def _profiled(self):
        """Times every libsumo call and the methods of OUTER (each call from Rust one crossing)
        and INNER (see Profile)."""
        prof = self.prof = Profile()
        self.S = _TimedModule(self.S, prof)
        for name in OUTER + INNER:
            setattr(self, name, prof.section("bridge." + name, getattr(self, name), name in OUTER))

    def profile_totals(self):
        """[(name, calls, exclusive seconds)] of this session, with the calibration:
        `overhead.leaf` and `overhead.section`, seconds per call."""
        if self.prof is None:
            return []
        leaf, section = self.prof.overheads()
        out = [(k, n, t) for k, (n, t) in sorted(self.prof.totals.items())]
        counts = [("count.cameras", len(self.cameras), 0.0)]
        return out + counts + [("overhead.leaf", 1, leaf), ("overhead.section", 1, section)]

    def start(self, argv):
        """Starts SUMO with argv (argv[0] is the program: "sumo" for libsumo, the sumo or
        sumo-gui binary for traci, which runs it on a free loopback port; traci's own
        "Retrying" chatter on stdout is swallowed)."""
        if self.traci:
            self.start_traci(argv)
        else:
            self.S.start(argv)

    def start_traci(self, argv):
        """Starts argv's sumo on a loopback port and connects to it (see PORT_TRIES)."""
        ports = candidate_ports()
        for _ in range(PORT_TRIES):
            port = next(ports)
            proc = subprocess.Popen(argv + ["--remote-port", str(port)])
            if wait_listening(proc, port):
                with contextlib.redirect_stdout(io.StringIO()):
                    self.S.init(port, host="127.0.0.1", proc=proc)
                return
            if not port_was_taken(argv):
                raise self.S.exceptions.FatalTraCIError("SUMO quit before it listened")
        raise self.S.exceptions.FatalTraCIError(
            "no free port: %d ports were taken before SUMO could listen" % PORT_TRIES
        )

    def close(self):
        self.S.close()

    def version(self):
        return self.S.getVersion()[1]

    def time(self):
        return self.S.simulation.getTime()

    def end_time(self):
        return self.S.simulation.getEndTime()

    def delta_t(self):
        return self.S.simulation.getDeltaT()

    def step(self):
        """Advances one step and reports it (Stepped): the time and the vehicles still
        expected (the driver steps with fleet_step)."""
        S = self.S
        S.simulationStep()
        return {"time": S.simulation.getTime(), "expected": S.simulation.getMinExpectedNumber()}

    def cameras_found(self):
        """Every POI of type "camera" (CameraPoi): id, position, raw range parameter."""
        S = self.S
        out = []
        for pid in S.poi.getIDList():
            if S.poi.getType(pid) != "camera":
                continue
            x, y = S.poi.getPosition(pid)
            param = lambda key: S.poi.getParameter(pid, key)
            out.append(
                {"id": pid, "x": x, "y": y, "range": param("range"), "fov": param("fov"), "heading": param("heading")}
            )
        return out

    def watch_vehicles(self, zones, ev_reach):
        """zones: [(x, y, r)] (the cameras' discs); from now on `observe` also reports the
        vehicles other than the EV whose front is within a zone or within ev_reach of the EV."""
        self.vehicle_zones = zones
        self.ev_reach = ev_reach

    def _positions(self, t):
        """Every vehicle's position (front bumper) at SUMO time t, asked once per step (a
        fleet's vehicles all observe the same step)."""
        when, pos = self.positions
        if when != t:
            V = self.S.vehicle
            pos = {vid: V.getPosition(vid) for vid in V.getIDList()}
            self.positions = (t, pos)
        return pos

    def _ids(self, t):
        """Every vehicle's id at SUMO time t, asked once per step."""
        cache = self._now(t)
        ids = cache.get("ids")
        if ids is None:
            ids = cache["ids"] = set(self.S.vehicle.getIDList())
        return ids

    def _vehicles(self, t, ex, ey):
        """The vehicles near the cameras and the EV (SUMO's front bumper position, angle,
        length and width: a Footprint), as indices into the step's list of bodies
        (`_footprint`)."""
        if self.vehicle_zones is None:
            return []
        cache = self._now(t)
        listed = cache.get("zoned")
        if listed is None:  # each vehicle, whether its front is in a camera's zone: once per step
            zones = self.vehicle_zones
            listed = cache["zoned"] = [
                (vid, x, y, any(math.hypot(x - cx, y - cy) <= r for cx, cy, r in zones))
                for vid, (x, y) in self._positions(t).items()
            ]
        out, ev, reach = [], self.ev, self.ev_reach
        for vid, x, y, zoned in listed:
            if vid == ev or not (zoned or math.hypot(x - ex, y - ey) <= reach):
                continue
            out.append(self._footprint(cache, vid, x, y))
        return out

    def _footprint(self, cache, vid, x, y):
        """Vehicle vid's body (Footprint), once per step: its index in the step's list of
        bodies (`fleet_observe_all`'s `footprints`)."""
        prints = cache["footprints"]
        k = prints.get(vid)
        if k is None:
            size = self._size(vid)
            bodies = cache.setdefault("footprint_list", [])
            k = prints[vid] = len(bodies)
            bodies.append({"id": vid, "x": x, "y": y, "angle": self.S.vehicle.getAngle(vid),
                           "length": size[0], "width": size[1]})
        return k

    def subscribe_cameras(self, cams):
        """cams: [(id, range)]; subscribes to the persons within range of each camera."""
        self.cameras = []
        for pid, rng in cams:
            self.S.poi.subscribeContext(pid, self.C.CMD_GET_PERSON_VARIABLE, rng, self.person_vars)
            self.cameras.append(pid)

    def take_ev(self, radius, change_speed=1.0, sumo_changes=False):
        """Takes control of the EV, subscribes to its position, speed, angle and lane and to
        the persons within radius of it, and describes its path (Route): the lanes it will
        drive, from the lane it departed on along SUMO's own connections (each junction's
        internal lanes included) with the lane changes its route needs (see _path), their
        shapes, the crossings that conflict with them (SUMO's internal foes that only
        pedestrians use), its body and its vehicle class. `change_speed` (m/s): the speed of
        its lane changes; `sumo_changes`: SUMO's own lane-change model drives its lanes."""
        S, ev = self.S, self.ev
        S.vehicle.setSpeedMode(ev, 32)  # the controller owns the speed (signals: see cosim.rs)
        if not sumo_changes:
            S.vehicle.setLaneChangeMode(ev, 0)
        self.dt = S.simulation.getDeltaT()
        self.late_changes = sumo_changes
        route = self.ev_route(change_speed)
        S.vehicle.subscribe(ev, self.ev_vars)
        S.vehicle.subscribeContext(ev, self.C.CMD_GET_PERSON_VARIABLE, radius, self.person_vars)
        return route

    def ev_route(self, change_speed):
        """The EV's Route from the lane it is on now, along the rest of its route (also after
        SUMO's own lane-change model moved it: `--sumo-lane-changes`); its crossings become
        the ones its observations report."""
        S, ev = self.S, self.ev
        vclass = S.vehicle.getVehicleClass(ev)
        first = S.vehicle.getLaneID(ev)
        edges = S.vehicle.getRoute(ev)[S.vehicle.getRouteIndex(ev):]
        if first.startswith(":"):
            raise ValueError("the EV's path is planned from a junction-internal lane %s" % first)
        start = (S.vehicle.getLanePosition(ev), S.vehicle.getLength(ev), change_speed * self.dt)
        pieces, internal, crossings, changes = self._path(first, edges, vclass, start)
        self.crossings = set(crossings)
        # crossing lane -> the signal controlling its entry link
        signals = self._crossing_signals()
        self.ped_signals = {c: signals[c] for c in self.crossings if c in signals}
        self.lane_changes[ev] = {"plan": [c.pop("command") for c in changes], "next": 0, "active": None}
        self.paths[ev] = self._junction_path(pieces, internal)
        crossings = [{"id": c, "shape": S.lane.getShape(c), "width": S.lane.getWidth(c)} for c in crossings]
        return {
            "lanes": pieces,
            "internal": internal,
            "crossings": crossings,
            "changes": changes,
            "lane_width": S.lane.getWidth(first),
            "vehicle_class": vclass,
            "length": S.vehicle.getLength(ev),
            "width": S.vehicle.getWidth(ev),
            "vtype": S.vehicle.getTypeID(ev),
            "accel": S.vehicle.getAccel(ev),
            "decel": S.vehicle.getDecel(ev),
            "max_speed": S.vehicle.getMaxSpeed(ev),
        }

    def _crossing_signals(self):
        """Every lane a signal's link enters -> that signal (the last one by
        `trafficlight.getIDList` order), asked once per run."""
        if self.crossing_signals is None:
            T, found = self.S.trafficlight, {}
            for tls in T.getIDList():
                for links in T.getControlledLinks(tls):
                    for frm, to, _ in links:
                        found[to] = tls
            self.crossing_signals = found
        return self.crossing_signals

    def _path(self, lane, edges, vclass, start):
        """The path from `lane` along `edges` (lane's edge first): on each edge the lanes the
        EV drives, each needed lane change at its place (see _edge_lanes), then the lane SUMO
        connects the last one to on the next edge, with the internal lanes of the connection.
        Returns the pieces (lane id, shape; a lane change is a piece of its own from where it
        leaves one lane to where it reaches the next), which of them are internal, the
        crossing lanes in conflict with any of them and the lane changes (LaneChange, each
        with its "command" for Session.commit_change). A route that no sequence of lanes SUMO
        connects and lets the EV change between can drive is refused here, before the run.
        `start`: the EV's front on `lane`, its length and the move of a lane-change step (m)."""
        S = self.S
        reach, direct = self._reachable(edges, vclass)
        # the lanes whose connection leads to a lane of the next edge that needs no change there
        onward = [{l for l in direct[i] if any(k[0] in direct[i + 1] for k in S.lane.getLinks(l))}
                  for i in range(len(edges) - 1)] + [direct[-1]]
        front, length, move = start
        pieces, internal, crossings, changes = [], [], [], []
        for i, edge in enumerate(edges):
            if lane not in reach[i]:
                raise ValueError(
                    "the EV's path reaches lane %s, from which no lane SUMO connects and lets "
                    "a %s change to leads along the rest of its route (%s)"
                    % (lane, vclass, " ".join(edges[i:]))
                )
            entry = front + LC_ENTRY if i == 0 else length + LC_ENTRY
            targets = onward[i] if self._change_sequence(lane, onward[i], vclass) else direct[i]
            lane = self._edge_lanes(lane, targets, vclass, (entry, move), pieces, changes)
            internal.extend([False] * (len(pieces) - len(internal)))
            if i + 1 == len(edges):
                break
            links = [l for l in S.lane.getLinks(lane) if l[0] in reach[i + 1]]
            link = next((l for l in links if l[0] in direct[i + 1]), links[0])
            nxt, via = link[0], link[4]
            while via:
                pieces.append((via, S.lane.getShape(via)))
                internal.append(True)
                for foe in S.lane.getInternalFoes(via):
                    if S.lane.getAllowed(foe) == ("pedestrian",) and foe not in crossings:
                        crossings.append(foe)
                links = [l for l in S.lane.getLinks(via) if l[0] == nxt]
                via = links[0][4] if links else ""
            lane = nxt
        return pieces, internal, crossings, changes

    def _lanes_of(self, edge, vclass):
        """The lanes of `edge` a `vclass` may drive on, rightmost first."""
        S = self.S
        out = []
        for k in range(S.edge.getLaneNumber(edge)):
            lane = "%s_%d" % (edge, k)
            allowed = S.lane.getAllowed(lane)
            if (not allowed or vclass in allowed) and vclass not in S.lane.getDisallowed(lane):
                out.append(lane)
        return out

    def _may_change(self, frm, to, vclass):
        """May a `vclass` change from lane `frm` to the neighbouring lane `to` (SUMO's change
        permissions, `lane.getChangePermissions`: 1 left, -1 right)?"""
        left = int(to.rsplit("_", 1)[1]) > int(frm.rsplit("_", 1)[1])
        return vclass in self.S.lane.getChangePermissions(frm, 1 if left else -1)

    def _reachable(self, edges, vclass):
        """Per edge of the route, last edge first: `direct[i]`, the lanes of edges[i] with a
        connection to a lane of reach[i + 1] (every drivable lane of the last edge), and
        `reach[i]`, the drivable lanes from which lane changes SUMO permits lead to one of
        them."""
        n = len(edges)
        reach, direct = [set()] * n, [set()] * n
        for i in range(n - 1, -1, -1):
            lanes = self._lanes_of(edges[i], vclass)
            if i == n - 1:
                direct[i] = set(lanes)
            else:
                direct[i] = {l for l in lanes if any(k[0] in reach[i + 1] for k in self.S.lane.getLinks(l))}
            found, todo = set(direct[i]), list(direct[i])
            while todo:
                to = todo.pop()
                k = lanes.index(to)
                for frm in lanes[max(0, k - 1):k] + lanes[k + 1:k + 2]:
                    if frm not in found and abs(int(frm.rsplit("_", 1)[1]) - int(to.rsplit("_", 1)[1])) == 1 \
                            and self._may_change(frm, to, vclass):
                        found.add(frm)
                        todo.append(frm)
            reach[i] = found
        return reach, direct

    def _edge_lanes(self, lane, targets, vclass, place, pieces, changes):
        """Appends the pieces of one edge to `pieces`: `lane` and, when it has no connection
        on (`targets`), the fewest lane changes to one that has, the first LC_ENTRY m after
        the EV's body is on the edge (`place`: that point, m along the lane, and the move of
        a lane-change step), each LC_GAP m after the last, all done LC_END m before the
        lane's end (with SUMO's own lane changes, `late_changes`, as late as that allows:
        SUMO changes before); returns the lane it ends on."""
        S = self.S
        seq = self._change_sequence(lane, targets, vclass)
        if seq is None:
            raise ValueError("no lane change leads from lane %s to one connected along the route" % lane)
        entry, move = place
        plans = [self._change_plan(frm, to, move) for frm, to in zip(seq, seq[1:])]
        if self.late_changes and plans:
            # SUMO's own model changes lanes: the path's changes end at their last legal place
            room = sum(p["steps"] * move + LC_GAP for p in plans) - LC_GAP
            entry = max(entry, S.lane.getLength(seq[-1]) - LC_END - room)
        at, begin = entry, 0.0
        for frm, to, plan in zip(seq, seq[1:], plans):
            plan["move"] = move
            end = at + plan["steps"] * move
            if end > S.lane.getLength(to) - LC_END:
                raise ValueError(
                    "the EV's route needs %d lane change(s) on edge %s (lanes %s), and lane %s "
                    "is too short for them: the last would end at %.1f m of its %.1f m"
                    % (len(seq) - 1, S.lane.getEdgeID(lane), " ".join(seq), to, end, S.lane.getLength(to))
                )
            pieces.append((frm, _cut(S.lane.getShape(frm), S.lane.getLength(frm), begin, at)))
            pieces.append(("%s>%s" % (frm, to), self._transition(frm, to, at, plan)))
            length = S.vehicle.getLength(self.ev)
            bands = [_cut(S.lane.getShape(l), S.lane.getLength(l), at - length, end) for l in (frm, to)]
            plan["to"], plan["from"] = to, frm
            changes.append({"piece": len(pieces) - 1, "steps": plan["steps"], "lane": to, "bands": bands,
                            "command": plan})
            at, begin = end + LC_GAP, end
        last = seq[-1]
        pieces.append((last, _cut(S.lane.getShape(last), S.lane.getLength(last), begin, None)))
        return last

    def _change_sequence(self, lane, targets, vclass):
        """The lanes from `lane` to the nearest lane of `targets` through neighbouring lanes
        SUMO lets a `vclass` change between ([lane] if it is one; None if there is none)."""
        edge = self.S.lane.getEdgeID(lane)
        lanes = self._lanes_of(edge, vclass)
        paths, seen = [[lane]], {lane}
        while paths:
            nxt = []
            for p in paths:
                if p[-1] in targets:
                    return p
                k = int(p[-1].rsplit("_", 1)[1])
                for to in ("%s_%d" % (edge, k - 1), "%s_%d" % (edge, k + 1)):
                    if to in lanes and to not in seen and self._may_change(p[-1], to, vclass):
                        seen.add(to)
                        nxt.append(p + [to])
            paths = nxt
        return None

    def _change_plan(self, frm, to, move):
        """How one lane change from `frm` to `to` runs in SUMO: its steps at `move` m each and
        its lateral progress after each step (fractions). With the sublane model
        (--lateral-resolution) goalcom moves the EV sideways itself (`vehicle.changeSublane`,
        at most its maxSpeedLat); with --lanechange.duration D SUMO moves it over D s; else
        SUMO's change is one step."""
        S, dt = self.S, self.dt
        wide = (S.lane.getWidth(frm) + S.lane.getWidth(to)) / 2.0
        left = int(to.rsplit("_", 1)[1]) > int(frm.rsplit("_", 1)[1])
        index = int(to.rsplit("_", 1)[1])
        if float(S.simulation.getOption("lateral-resolution")) > 0:
            n = max(1, math.ceil(wide / (S.vehicle.getMaxSpeedLat(self.ev) * dt) - 1e-9))
            lat = (wide if left else -wide) / n
            return {"index": index, "steps": n, "lat": lat, "fractions": [k / n for k in range(1, n)]}
        duration = float(S.simulation.getOption("lanechange.duration"))
        n = max(1, math.ceil(duration / dt - 1e-9)) if duration > 0 else 1
        fractions = [min(1.0, k * dt / duration) for k in range(1, n)]
        return {"index": index, "steps": n, "lat": None, "fractions": fractions}

    def _transition(self, frm, to, at, plan):
        """The EV's front over a lane change that starts `at` m along `frm`: where it is
        before and after each of its steps (plan["move"] m each), from the lane it leaves to
        the lane it reaches."""
        S, move = self.S, plan["move"]
        a, b = S.lane.getShape(frm), S.lane.getShape(to)
        la, lb = S.lane.getLength(frm), S.lane.getLength(to)
        pts = [_point(a, la, at)]
        for k, f in enumerate(plan["fractions"], 1):
            (xa, ya), (xb, yb) = _point(a, la, at + k * move), _point(b, lb, at + k * move)
            pts.append((xa + f * (xb - xa), ya + f * (yb - ya)))
        pts.append(_point(b, lb, at + plan["steps"] * move))
        return pts

    def _persons(self, results, t):
        """Persons (Person) of a context subscription's results at SUMO time t. `entering` is the state of
        the crossing's own link (`_crossing_state`, whichever end the person waits at) when
        the crossing it walks onto next conflicts with the EV's path: G/g green, M major
        (pedestrians have priority), m minor (vehicles have priority), r red, ...; "on" when
        the person is on such a crossing; "" otherwise. A red whose signal switches within the
        next step reads "r+": the person may step out when it turns green at the start of that
        step."""
        out, crossings = [], self.crossings
        for pid, v in results.items():
            base = self._person(t, pid, v)
            lane = base["lane"]
            entering = "on" if lane in crossings else ""
            if crossings and not entering:
                nxt = self._next_edge(t, pid) + "_0"
                if nxt in crossings:
                    entering = self._crossing_now(t, nxt)
            # (the step's one dict of the person, unless `entering` is this vehicle's own)
            out.append(base if not entering else dict(base, entering=entering))
        return out

    def _now(self, t):
        """The cache of SUMO time t (a fleet's vehicles all observe the same step): what the
        fleet's observations share, asked once per step."""
        if self.now[0] != t:
            self.now = (t, {"persons": {}, "next": {}, "crossing": {}, "footprints": {}})
        return self.now[1]

    def _person(self, t, pid, v):
        """Person pid (a Person, `entering` "") from its subscription results `v`, once per step."""
        persons = self._now(t)["persons"]
        p = persons.get(pid)
        if p is None:
            C = self.C
            x, y = v[C.VAR_POSITION]
            speed = v[C.VAR_SPEED]
            a = math.radians(v[C.VAR_ANGLE])
            p = persons[pid] = {
                "id": pid,
                "x": x,
                "y": y,
                "vx": speed * math.sin(a),
                "vy": speed * math.cos(a),
                "lane": v[C.VAR_LANE_ID],
                "width": self._width(pid),
                "entering": "",
            }
        return p

    def _next_edge(self, t, pid):
        """`person.getNextEdge`, once per person per step."""
        nxt = self._now(t)["next"]
        e = nxt.get(pid)
        if e is None:
            e = nxt[pid] = self.S.person.getNextEdge(pid)
        return e

    def _crossing_now(self, t, crossing):
        """`_crossing_state`, once per crossing per step (its signal is the same for every
        vehicle whose path it crosses)."""
        states = self._now(t)["crossing"]
        state = states.get(crossing)
        if state is None:
            state = states[crossing] = self._crossing_state(crossing)
        return state

    def _camera_persons(self, t):
        """Each camera's persons (Person, `entering` ""), in camera order, and where they
        stand (lane -> [(camera, index)]): SUMO's subscription results read once per step for
        the whole fleet."""
        cache = self._now(t)
        cams = cache.get("cameras")
        if cams is None:
            poi, lists, where = self.S.poi, [], {}
            for k, c in enumerate(self.cameras):
                results = poi.getContextSubscriptionResults(c) or {}
                persons = [self._person(t, pid, v) for pid, v in results.items()]
                for j, p in enumerate(persons):
                    where.setdefault(p["lane"], []).append((k, j))
                lists.append(persons)
            cams = cache["cameras"] = (lists, where)
        return cams

    def _next_lanes(self, t):
        """Where the cameras' persons walk next (the first lane of `person.getNextEdge`) ->
        [(camera, index)], once per step, when a vehicle's path has crossings."""
        cache = self._now(t)
        nxt = cache.get("next_lanes")
        if nxt is None:
            nxt = cache["next_lanes"] = {}
            for k, persons in enumerate(self._camera_persons(t)[0]):
                for j, p in enumerate(persons):
                    nxt.setdefault(self._next_edge(t, p["id"]) + "_0", []).append((k, j))
        return nxt

    def _entering(self, t):
        """The EV's own `entering` of the cameras' persons (as `_persons` has it):
        [(camera, index, state)] of those on or walking next onto a crossing of its path."""
        crossings = self.crossings
        if not crossings:
            return []
        where, out, on = self._camera_persons(t)[1], [], set()
        for c in crossings:
            for k, j in where.get(c, ()):
                out.append((k, j, "on"))
                on.add((k, j))
        nxt = self._next_lanes(t)
        for c in crossings:
            for k, j in nxt.get(c, ()):
                if (k, j) not in on:
                    out.append((k, j, self._crossing_now(t, c)))
        return out

    def _incoming(self):
        """Every lane's entries, asked once per run: lane -> [(lane, k)] where link k of
        `lane.getLinks(lane)` enters it (an internal lane is entered by the link that has it
        as `via`, a crossing by the link from the walking area at the end SUMO stores it at)."""
        if self.incoming is None:
            inc = {}
            for lane in self.S.lane.getIDList():
                for k, link in enumerate(self.S.lane.getLinks(lane)):
                    inc.setdefault(link[4] or link[0], []).append((lane, k))
            self.incoming = inc
        return self.incoming

    def _entry_link(self, lane):
        """The link (a `lane.getLinks` tuple, its state now) that enters `lane`, an internal
        lane or a crossing, None if it has none."""
        entries = self._incoming().get(lane)
        if not entries:
            return None
        frm, k = entries[0]
        return self.S.lane.getLinks(frm)[k]

    def _crossing_state(self, crossing):
        """The state of a crossing's own link (G/g green, M major, m minor, r red, ...), which
        holds for a person waiting at either end: SUMO stores the link into a crossing only at
        the walking area where it starts, and a person at the other end walks it on that
        link's state too (its signal's, `trafficlight.getControlledLinks`). A red whose signal
        switches within the next step reads "r+"; "?" without a link."""
        link = self._entry_link(crossing)
        state = link[5] if link else "?"
        if state in ("r", "R") and self._switching(crossing):
            state = "r+"
        return state

    def _switching(self, crossing):
        """Does the signal of the crossing's entry link switch within the next step?"""
        tls = self.ped_signals.get(crossing)
        if tls is None:
            return False
        S = self.S
        return S.trafficlight.getNextSwitch(tls) - S.simulation.getTime() <= self.dt + 1e-9

    def _leader_gap(self):
        """Gap (m) from the EV's front + minGap to the back of the vehicle ahead on its lanes
        within 50 m (`vehicle.getLeader`), None without one."""
        leader = self.S.vehicle.getLeader(self.ev, 50.0)
        return leader[1] if leader and leader[0] else None

    def _junction_foes(self, vid, t):
        """`vehicle.getJunctionFoes` of vehicle vid, asked once per step: its conflicts with
        the vehicles approaching its next junctions, looking far enough ahead for 4 s at its
        speed."""
        when, cache = self.foes
        if when != t:
            cache = {}
            self.foes = (t, cache)
        foes = cache.get(vid)
        if foes is None:
            V = self.S.vehicle
            foes = cache[vid] = V.getJunctionFoes(vid, JUNCTION_LOOK + 4.0 * V.getSpeed(vid))
        return foes

    def _junction_gap(self, t, ev_state):
        """How far (m) the EV may still move before a junction conflict area it must keep out
        of, None if there is none (docs/fleets.md, vehicle safety). SUMO's own view of each
        conflict is read from the other vehicle's side: `vehicle.getJunctionFoes` of a vehicle
        V near the EV lists the EV when the EV approaches a conflict with V's path.
        - V must yield to the EV: while the EV is still before the junction, it waits at its
          stop line if V is in the conflict area or moving and able to reach it within 1.5
          steps at its speed and its vType's acceleration (a car that set off); once inside
          the junction the EV goes on (V waits for it, as SUMO's model has it) unless V has
          entered its conflicting junction lane and moves, or is in the area, then it stops
          JUNCTION_KEEP m before the area (or where it is). (A V that stands on its junction
          lane waits for the EV: stopping for it would be a deadlock.)
        - Else (the EV must yield, or neither): the EV keeps JUNCTION_GAP m before the area
          while V is in it or, at its present speed, reaches it before the EV, at its own
          present speed (at least 1 m/s), has left it; a conflict on a lane entered at an
          internal junction (`_split_ahead`) is waited for before that lane.
        V is one of SUMO's vehicles; then the areas of the next junction held by any vehicle,
        controlled ones included (`_occupancy_gap`), and the watchdog (`_watch`)."""
        V, ev, dt, gap = self.S.vehicle, self.ev, self.dt, None
        ex, ey, speed, lane = ev_state
        inside = lane.startswith(":")
        split = self._split_ahead(lane, V.getLanePosition(ev))
        for vid, (x, y) in self._positions(t).items():
            if vid == ev or vid in self.paths:
                continue  # (controlled vehicles: the occupancy rule's right of way)
            if math.hypot(x - ex, y - ey) > JUNCTION_NEAR:
                continue
            for f in self._junction_foes(vid, t):
                # from vid's side: ego = vid, foe = the EV
                if f[0] != ev or f[2] <= 0.0 or f[3] <= 0.0:
                    continue
                v = V.getSpeed(vid)
                if f[7] and inside:
                    if f[1] > 0.0 and (V.getLaneID(vid) != f[5] or v <= 0.1):
                        continue
                    stop = max(0.0, f[2] - JUNCTION_KEEP)
                elif f[7]:
                    soon = 1.5 * dt
                    reach = self._reach(vid, v, soon)
                    if f[1] > 0.0 and not (v > 0.1 and f[1] <= reach):
                        continue
                    line = self.S.lane.getLength(lane) - V.getLanePosition(ev)
                    stop = min(f[2] - JUNCTION_GAP, line)
                else:
                    if f[1] > 0.0 and not (v > 0.1 and f[1] <= v * f[4] / max(speed, 1.0)):
                        continue
                    stop = f[2] - JUNCTION_GAP
                    if split is not None and split[0] < f[2]:
                        stop = min(stop, split[1])
                gap = stop if gap is None else min(gap, stop)
        held = self._occupancy_gap(t, lane, V.getLanePosition(ev))
        if held is not None:
            gap = held[0] if gap is None else min(gap, held[0])
        box = self._box_ahead(lane, V.getLanePosition(ev))
        if box is not None and not self._room_after(box[1]):
            gap = box[0] if gap is None else min(gap, box[0])
        self._watch(t, speed, held)
        return gap

    def _box_ahead(self, lane, pos):
        """The next junction's conflict areas on the EV's path when its front has not reached
        them yet: (stop, end), the distances (m) from its front to JUNCTION_GAP m before the
        first and to the end of the last; None if it has none ahead or is in one."""
        first, last = None, None
        for _, start, _, areas in self._junction_ahead(lane, pos):
            for _, a, b, _, _ in areas:
                first = start + a if first is None else min(first, start + a)
                last = start + b if last is None else max(last, start + b)
        if first is None or first <= 0.0:
            return None
        return max(0.0, first - JUNCTION_GAP), last

    def _room_after(self, end):
        """Is there room for the EV beyond a junction's last conflict area `end` m ahead of its
        front, before its leader (`vehicle.getLeader`, where the leader's back will be BOX_LOOK
        s on at its present speed)? A vehicle that enters a junction it cannot leave stands in
        other movements' way (SUMO's cars drive into it)."""
        V = self.S.vehicle
        leader = V.getLeader(self.ev, 50.0)
        if not leader or not leader[0]:
            return True
        return leader[1] + V.getSpeed(leader[0]) * BOX_LOOK - end >= self._size(self.ev)[0]

    def _path_ahead(self, lane):
        """The EV's occupancy path (`_junction_path`) from the entry it is on (`lane`, or the
        edge of a non-internal lane) on, and whether it entered that entry at an internal
        junction (the second half of a left turn: it is committed there); None if it is on
        none."""
        path = self.paths.get(self.ev, ())
        here = lane if lane.startswith(":") else lane.rsplit("_", 1)[0]
        k = next((i for i, p in enumerate(path) if p[0] == here), None)
        if k is None:
            return None
        return path[k:], k > 0 and path[k - 1][2] and path[k][2]

    def _split_ahead(self, lane, pos):
        """Where the EV waits for a conflict on the next lane of its path entered at an
        internal junction (the second half of a left turn), in the junction it is in or the
        next one: (start, wait), the distances (m) from its front to that lane's start and to
        its waiting point, None if there is none or the EV is on it. It waits SPLIT_GAP m
        before the lane unless its body would stand in a conflict area of the lanes before it
        (another movement's path, which SUMO's vehicles on it may drive through), then
        JUNCTION_GAP m before that area."""
        ahead = self._path_ahead(lane)
        if ahead is None or ahead[1]:
            return None
        start, inside_seen, before = -pos, False, []
        for _, length, inside, areas in ahead[0]:
            if start > JUNCTION_NEAR or (inside_seen and not inside):
                return None
            if inside_seen and inside:
                if start <= 0.0:
                    return None
                wait, body = start - SPLIT_GAP, self._size(self.ev)[0]
                for a, b in sorted(before, reverse=True):
                    if a - JUNCTION_GAP < wait and b + AREA_MARGIN > wait - body:
                        wait = a - JUNCTION_GAP
                return start, max(0.0, wait)
            inside_seen = inside_seen or inside
            before += [(start + area[1], start + area[2]) for area in areas]
            start += length
        return None

    def _junction_path(self, lanes, internal):
        """The EV's path for the occupancy rule: each lane with its length, whether it is
        internal, and an internal lane's conflict areas with the internal lanes vehicles use
        (`lane.getInternalFoes`, `_area`): [(foe, a, b, fa, fb)]."""
        L, out = self.S.lane, []
        for (lane, _), inside in zip(lanes, internal):
            if not inside:
                # an edge's lanes and lane changes are one entry: the EV's distance to the
                # junction is its edge's length less its position on whichever lane it is
                edge = lane.split(">")[0].rsplit("_", 1)[0]
                if not (out and out[-1][0] == edge):
                    out.append((edge, L.getLength(lane.split(">")[0]), False, []))
                continue
            areas = []
            for foe in L.getInternalFoes(lane):
                area = None if L.getAllowed(foe) == ("pedestrian",) else self._area(lane, foe)
                if area is not None:
                    areas.append((foe,) + area)
            out.append((lane, L.getLength(lane), inside, areas))
        return out

    def _area(self, lane, foe):
        """Where internal lanes `lane` and `foe` conflict: (a, b) along `lane`, (fa, fb) along
        `foe` (m; `near_stretch` of each centre line within half the two lanes' widths of the
        other's); None where they never come that close. Once per pair."""
        key = (lane, foe)
        if key not in self.areas:
            L = self.S.lane
            p, q = L.getShape(lane), L.getShape(foe)
            reach = 0.5 * (L.getWidth(lane) + L.getWidth(foe))
            mine, theirs = near_stretch(p, q, reach), near_stretch(q, p, reach)
            if mine is None or theirs is None:
                self.areas[key] = None
            else:
                n, m = L.getLength(lane), L.getLength(foe)
                self.areas[key] = (mine[0] * n, mine[1] * n, theirs[0] * m, theirs[1] * m)
        return self.areas[key]

    def _lane_vehicles(self, t, lane):
        """The vehicles on `lane`, on a lane it leads to (whose back may still be on it) and on
        a lane that enters it, at SUMO time t, in `lane`'s coordinates: [(id, back, front,
        speed)] (m, m/s). Once per lane per step."""
        when, cache = self.on_lanes
        if when != t:
            cache = {}
            self.on_lanes = (t, cache)
        out = cache.get(lane)
        if out is None:
            L, V, out = self.S.lane, self.S.vehicle, []
            near = [(lane, 0.0)]
            near += [(frm, -L.getLength(frm)) for frm, _ in self._incoming().get(lane, ())]
            near += [(link[4] or link[0], L.getLength(lane)) for link in L.getLinks(lane)]
            for other, offset in near:
                for vid in L.getLastStepVehicleIDs(other):
                    front = offset + V.getLanePosition(vid)
                    out.append((vid, front - self._size(vid)[0], front, V.getSpeed(vid)))
            cache[lane] = out
        return out

    def _occupancy_gap(self, t, lane, pos):
        """How far (m) the EV may move before the next conflict area of its path that another
        vehicle holds (`_holder`), read from the vehicles on the foe lanes themselves, with
        the vehicle that holds it and whether the EV yields to it: (gap, id, yields), None if
        no area is held. Only the next junction counts (its internal lanes up to the lane
        after it); an area the EV's front has reached it goes on through and clears, also
        where that foe lane's conflict goes on over the next internal lane."""
        held, entered = None, set()
        wait = self._split_ahead(lane, pos)
        V = self.S.vehicle
        body, speed = self._size(self.ev)[0], V.getSpeed(self.ev)
        reach = V.getAllowedSpeed(self.ev) * self.dt  # as far as the EV may go in this step
        for name, start, split, areas in self._junction_ahead(lane, pos):
            # a lane entered at an internal junction (the second half of a left turn): the EV
            # waits for its held areas before its start (`_split_ahead`: SUMO's vehicles yield
            # to one already on it); once on it, it goes on unless the area itself is held
            for foe, a, b, fa, fb in areas:
                # an area the front has reached, and the same foe lane's area on the next lane
                # (one conflict split by an internal junction), it goes on through
                if start + a <= 0.0 or foe in entered:
                    entered.add(foe)
                    continue
                clear = 0.0
                if start + a - JUNCTION_GAP <= reach:
                    clear = (start + b + body + AREA_MARGIN) / max(speed, 1.0)
                who = self._holder(t, name, foe, (a, b, fa, fb), split and start <= 0.0, clear)
                if who is None:
                    continue
                stop = start + a - JUNCTION_GAP
                if split and wait is not None:
                    stop = min(stop, wait[1])
                if held is None or stop < held[0]:
                    held = (stop,) + who
        return held

    def _junction_ahead(self, lane, pos):
        """The entries of the EV's path through the next junction (its internal lanes up to
        the lane after it, within JUNCTION_NEAR m), from the one it is on (`_path_ahead`):
        (name, start, split, areas), start the distance (m) from its front to the entry's
        start, split whether it is entered at an internal junction."""
        ahead = self._path_ahead(lane)
        if ahead is None:
            return
        start, inside_seen = -pos, ahead[1]
        for name, length, inside, areas in ahead[0]:
            if start > JUNCTION_NEAR or (inside_seen and not inside):
                return
            yield name, start, inside_seen and inside, areas
            inside_seen = inside_seen or inside
            start += length

    def _holder(self, t, lane, foe, area, committed=False, clear=0.0):
        """The vehicle that keeps the EV (on internal lane `lane`) out of the conflict area
        (fa, fb) of internal lane `foe`, with whether the EV yields to it (else it is in the
        way), None if none:
        - any vehicle with its body in the area (AREA_MARGIN m around it);
        - one of SUMO's before it, inside the junction (on `foe`), that may reach it within 1.5
          steps at its speed and its vType's acceleration, standing or not (it may set off as
          the EV does); or approaching it on the lane before, moving and able to;
        - one of SUMO's that moves, does not brake (`_cruising`) and, at its speed, reaches
          the area within `clear` s (the time the EV, about to enter, needs to have left it),
          up to ENTER_REACH m back on the lanes leading to `foe` (`_upstream`): gap
          acceptance, as SUMO's own vehicles do it;
        - a controlled one before it that has the right of way (`_first`) and could reach it
          within the step at its top speed (`vehicle.getAllowedSpeed`), or that is committed
          (on a lane entered at an internal junction, `_split_on`).
        Once the EV is `committed` (on a lane entered at an internal junction), only a body in
        the area keeps it out."""
        a, b, fa, fb = area
        dt, soon = self.dt, 1.5 * self.dt
        for vid, back, front, v in self._lane_vehicles(t, foe):
            if vid == self.ev or back >= fb + AREA_MARGIN:
                continue
            gap = fa - AREA_MARGIN - front
            if gap < 0.0:
                if self._waits_beside(vid, v, lane, foe, a, b):
                    continue
                return vid, False
            if committed:
                continue
            if vid in self.paths:
                if self._split_on(vid, foe):
                    return vid, True
                if self._first(t, vid, foe, lane) and self.S.vehicle.getAllowedSpeed(vid) * dt >= gap:
                    return vid, True
            elif (front >= 0.0 or v > 0.1) and self._reach(vid, v, soon) >= gap:
                return vid, True
            elif v > 0.1 and v * clear >= gap and self._cruising(vid):
                return vid, True
        if committed or clear <= 0.0:
            return None
        for vid, front, v in self._upstream(foe, ENTER_REACH):
            if vid != self.ev and vid not in self.paths and v > 0.1 and v * clear >= fa - AREA_MARGIN - front and self._cruising(vid):
                return vid, True
        return None

    def _waits_beside(self, vid, v, lane, foe, a, b):
        """Does SUMO's vehicle vid, whose body is in the conflict area (a, b) of the EV's
        internal lane `lane` with its own lane `foe`, stand waiting for the EV clear of the
        band the EV's body sweeps through the area? It stands (v ≤ 0.1 m/s), the link into
        `foe` has no priority over the link into `lane`, and its body (`body_distance`, from
        its position and angle) keeps BESIDE_GAP m off that band. (The areas are the lanes'
        widths: a left-turner at its internal stop is in one, and it waits for the EV, which
        waited for it: `sumo/city` with departLane 2, seed 2, stood 921 s to the end.)"""
        if vid in self.paths or v > 0.1:
            return False
        theirs, mine = self._entry_link(foe), self._entry_link(lane)
        if not (theirs and mine and mine[1] and not theirs[1]):
            return False
        L, V = self.S.lane, self.S.vehicle
        length, width = self._size(vid)
        front, angle = V.getPosition(vid), V.getAngle(vid)
        band = _cut(L.getShape(lane), L.getLength(lane), a - AREA_MARGIN, b + AREA_MARGIN)
        room = 0.5 * self._size(self.ev)[1] + BESIDE_GAP
        for p, q in zip(band, band[1:]):
            n = max(1, math.ceil(math.dist(p, q) / AREA_STEP))
            for k in range(n + 1):
                x, y = p[0] + (q[0] - p[0]) * k / n, p[1] + (q[1] - p[1]) * k / n
                if body_distance(x, y, front, angle, length, width) < room:
                    return False
        return True

    def _cruising(self, vid):
        """Is SUMO's vehicle vid not braking (`vehicle.getAcceleration` ≥ 0)? One that brakes
        may be yielding to the EV: waiting for it over a long horizon would be a deadlock."""
        return self.S.vehicle.getAcceleration(vid) >= 0.0

    def _split_on(self, vid, lane):
        """Is controlled vehicle vid on `lane`, a lane of its path entered at an internal
        junction (committed, as SUMO has it)?"""
        path = self.paths.get(vid, ())
        i = next((i for i, p in enumerate(path) if p[0] == lane), 0)
        return i > 0 and path[i - 1][2] and path[i][2] and self.S.vehicle.getLaneID(vid) == lane

    def _first(self, t, vid, foe, lane):
        """Does controlled vehicle vid (bound for internal lane `foe`) go before the EV (bound
        for `lane`)? SUMO's right of way: the priority of the links that enter the two lanes,
        else SUMO's response between the two vehicles (`vehicle.getJunctionFoes` of the EV,
        while both approach), else each yields to the other, unless the watchdog released
        one (`_watch`)."""
        if (vid, self.ev) in self.flipped or (self.ev, vid) in self.flipped:
            return (vid, self.ev) in self.flipped
        theirs, mine = self._entry_link(foe), self._entry_link(lane)
        if theirs and mine and theirs[1] != mine[1]:
            return theirs[1]
        for f in self._junction_foes(self.ev, t):
            if f[0] == vid and f[7] != f[8]:
                return f[7]
        return True

    def _watch(self, t, speed, held):
        """The watchdog: notes whom the EV stands waiting for (a controlled vehicle holding its
        next conflict area, `_occupancy_gap`); when the controlled vehicles have stood WATCHDOG
        s in a cycle each waiting for the next, the first of them by id that yields (rather than
        finds the other in its way) goes before the one it waits for from now on."""
        ev = self.ev
        if held is None or held[1] not in self.paths or speed > 0.1 or held[0] > 0.1:
            self.waits.pop(ev, None)
            return
        before = self.waits.get(ev)
        since = before[1] if before and before[0] == held[1] else t
        self.waits[ev] = (held[1], since, held[2])
        cycle, vid = [], ev
        while vid in self.waits and vid not in cycle:
            cycle.append(vid)
            vid = self.waits[vid][0]
        if vid != ev or any(t - self.waits[c][1] < WATCHDOG for c in cycle):
            return
        yielding = sorted(c for c in cycle if self.waits[c][2])
        if yielding:
            go, other = yielding[0], self.waits[yielding[0]][0]
            self.flipped.discard((other, go))
            self.flipped.add((go, other))
            for c in cycle:
                self.waits.pop(c, None)

    def _size(self, vid):
        """A vehicle's (length, width) (m), asked once per vehicle."""
        size = self.vehicle_sizes.get(vid)
        if size is None:
            size = self.vehicle_sizes[vid] = (self.S.vehicle.getLength(vid), self.S.vehicle.getWidth(vid))
        return size

    def _reach(self, vid, v, t):
        """How far (m) vehicle vid, at v m/s now, may go in t s at its vType's acceleration."""
        return v * t + 0.5 * self._accel(vid) * t * t

    def _accel(self, vid):
        """A vehicle's vType acceleration (m/s²), asked once per vehicle."""
        a = self.accels.get(vid)
        if a is None:
            a = self.accels[vid] = self.S.vehicle.getAccel(vid)
        return a

    def _width(self, pid):
        w = self.widths.get(pid)
        if w is None:
            w = self.widths[pid] = self.S.person.getWidth(pid)
        return w

    def observe(self):
        """What the controller needs before it decides (Observation): the time, the EV (from
        its subscription; None once it has left the network), the persons per camera and
        those near the EV, and the vehicles that may hide them (see watch_vehicles)."""
        S, C, ev = self.S, self.C, self.ev
        t = S.simulation.getTime()
        if ev not in self._ids(t):
            return {"time": t, "ev": None, "entering": [], "near_ev": [], "vehicles": []}
        v = S.vehicle.getSubscriptionResults(ev)
        x, y = v[C.VAR_POSITION]
        return {
            "time": t,
            "ev": {
                "x": x,
                "y": y,
                "speed": v[C.VAR_SPEED],
                "angle": v[C.VAR_ANGLE],
                "lane": v[C.VAR_LANE_ID],
                "leader_gap": self._leader_gap(),
                "junction_gap": self._junction_gap(t, (x, y, v[C.VAR_SPEED], v[C.VAR_LANE_ID])),
                "change_clear": self._change_clear(),
                "signals": [("%s#%d" % (tls, i), d, state) for tls, i, d, state in S.vehicle.getNextTLS(ev)],
            },
            "entering": self._entering(t),
            "near_ev": self._persons(S.vehicle.getContextSubscriptionResults(ev) or {}, t),
            "vehicles": self._vehicles(t, x, y),
        }

    # Fleets (`goalcom sumo --ev a,b,c` or `--ev-type TYPE`): several controlled vehicles, each
    # taken when it departs; `self.ev` is switched to the vehicle a call is about.

    def fleet_setup(self, ids, vtype):
        """ids: the vehicle ids to control; vtype: control every vehicle of this vType too
        ("" for none)."""
        self.fleet_ids, self.fleet_type = set(ids), vtype

    def fleet_take(self, ev, radius, change_speed, sumo_changes):
        """take_ev for one vehicle of the fleet (its crossings are kept for its observations)."""
        self.ev = ev
        route = self.take_ev(radius, change_speed, sumo_changes)
        self.fleet[ev] = (self.crossings, self.ped_signals)
        return route

    def fleet_replan(self, ev, change_speed):
        """ev_route for one vehicle of the fleet: its path planned afresh from the lane it is on
        (SUMO's own lane-change model moved it)."""
        self.ev = ev
        route = self.ev_route(change_speed)
        self.fleet[ev] = (self.crossings, self.ped_signals)
        return route

    def commit_change(self, ev):
        """Starts vehicle ev's next planned lane change in the coming step: SUMO's change
        (`vehicle.changeLane`, over --lanechange.duration if set) or, with the sublane model,
        goalcom's own sideways move of plan["lat"] m in each of its steps
        (`vehicle.changeSublane`, see lateral_moves)."""
        state = self.lane_changes[ev]
        c = state["plan"][state["next"]]
        state["next"] += 1
        if c["lat"] is None:
            self.S.vehicle.changeLane(ev, c["index"], (c["steps"] + 1) * self.dt)
        else:
            state["active"] = [c["steps"], c["lat"]]

    def lateral_moves(self):
        """The sublane model: each running lane change's sideways move of this step (none for
        a vehicle that has left the network: SUMO removed or teleported it)."""
        for ev, state in self.lane_changes.items():
            active = state["active"]
            if active and ev in self.S.vehicle.getIDList():
                self.S.vehicle.changeSublane(ev, active[1])
                active[0] -= 1
                if active[0] == 0:
                    state["active"] = None

    def _change_clear(self):
        """Whether the EV's next lane change may start now (None: none is due on its lane):
        - each vehicle ahead on the target lane (`lane.getLastStepVehicleIDs`), or on the EV's
          lane with its own next change to the target lane (`_changing_to`), has its rear more
          than the change's length, LC_GAP m and the EV's minGap beyond the EV's front (SUMO
          counts a gap under the follower's minGap as a collision);
        - each one behind, also one still on a lane leading into the target lane (up to
          LC_BEHIND m before its start: a car coming out of the junction behind), stays behind
          the EV's rear over the change and a second more by its minGap and LC_GAP m at its
          present speed, one inside the junction also with its vType's acceleration (a car
          standing at the junction's internal stop may set off; one queued beside the EV or at
          a red light before the junction waits);
        - no vehicle on the lane beyond the target lane that overlaps the change's stretch
          (LC_GAP m and that vehicle's reach over the change around it) signals a change
          towards the target lane or, moving, needs it for its route (SUMO's own model may
          change in the same step).
        """
        S, ev = self.S, self.ev
        state = self.lane_changes.get(ev)
        if not state or state["next"] >= len(state["plan"]):
            return None
        c = state["plan"][state["next"]]
        if S.vehicle.getLaneID(ev) != c["from"]:
            return None
        V = S.vehicle
        front = V.getLanePosition(ev)
        rear = front - V.getLength(ev)
        span, took = c["steps"] * c["move"], c["steps"] * self.dt + 1.0
        lane = [(vid, V.getLanePosition(vid), V.getSpeed(vid), False) for vid in S.lane.getLastStepVehicleIDs(c["to"])]
        lane += [(vid, V.getLanePosition(vid), V.getSpeed(vid), False) for vid in S.lane.getLastStepVehicleIDs(c["from"])
                 if vid != ev and self._changing_to(vid, c["to"])]
        lane += [(vid, at, v, V.getLaneID(vid).startswith(":")) for vid, at, v in self._upstream(c["to"], LC_BEHIND)]
        for vid, at, v, up in lane:
            if vid == ev:
                continue
            if at > front:
                if at - V.getLength(vid) - front - V.getMinGap(ev) < span + LC_GAP:
                    return False
            elif rear - at < max(0.0, (self._reach(vid, v, took) if up else v * took) - span) + V.getMinGap(vid) + LC_GAP:
                return False
        return not self._beyond_changing(c, rear - LC_GAP, front + span + LC_GAP, took)

    def _changing_to(self, vid, lane):
        """Is `lane` the target of controlled vehicle vid's next lane change (it may start in
        this step too)?"""
        state = self.lane_changes.get(vid)
        return bool(state) and state["next"] < len(state["plan"]) and state["plan"][state["next"]]["to"] == lane

    def _beyond_changing(self, c, lo, hi, took):
        """Does a vehicle on the lane beyond lane change c's target lane, overlapping [lo, hi]
        (m along it, widened by its reach over the change's `took` s), signal a change towards the target
        lane (`vehicle.getSignals`: bit 0 the right blinker, bit 1 the left) or, moving, need a
        lane on that side for its route (`_needs_side`)?"""
        edge, to, frm = c["to"].rsplit("_", 1)[0], int(c["to"].rsplit("_", 1)[1]), int(c["from"].rsplit("_", 1)[1])
        beyond = to + (to - frm)
        if beyond < 0 or beyond >= self.S.edge.getLaneNumber(edge):
            return False
        V, bit = self.S.vehicle, 1 if to > frm else 2  # moving left: they come from the left, blinking right
        for vid in self.S.lane.getLastStepVehicleIDs("%s_%d" % (edge, beyond)):
            at, v = V.getLanePosition(vid), V.getSpeed(vid)
            if at + self._reach(vid, v, took) > lo and at - V.getLength(vid) < hi:
                if V.getSignals(vid) & bit or (v > 0.1 and self._needs_side(vid, -1 if to > frm else 1)):
                    return True
        return False

    def _needs_side(self, vid, side):
        """Does vehicle vid's route need a lane on `side` of its lane (-1 right, 1 left; its
        best-lane offset, `vehicle.getBestLanes`), so that SUMO's own model may change there?"""
        here = self.S.vehicle.getLaneID(vid)
        for lane, _, _, offset, _, _ in self.S.vehicle.getBestLanes(vid):
            if lane == here:
                return offset * side > 0
        return False

    def _upstream(self, lane, reach):
        """The vehicles on the lanes that lead into `lane` (a junction's internal lanes and the
        lanes before them, with every lane of such a lane's edge: SUMO's cars change lanes on
        the way), up to `reach` m back from its start: [(id, front, speed)], the front in
        `lane`'s coordinates (negative)."""
        L, V = self.S.lane, self.S.vehicle
        out, todo, seen = [], [(lane, 0.0)], {lane}
        while todo:
            here, offset = todo.pop()
            for frm, _ in self._incoming().get(here, ()):
                at = offset - L.getLength(frm)
                group = [frm] if frm.startswith(":") else self._lanes_of_edge(frm)
                for other in group:
                    if other in seen:
                        continue
                    seen.add(other)
                    out += [(v, at + V.getLanePosition(v), V.getSpeed(v)) for v in L.getLastStepVehicleIDs(other)]
                    if -at < reach:
                        todo.append((other, at))
        return out

    def _lanes_of_edge(self, lane):
        """Every lane of `lane`'s edge, asked once per edge."""
        edge = lane.rsplit("_", 1)[0]
        lanes = self.edge_lanes.get(edge)
        if lanes is None:
            lanes = self.edge_lanes[edge] = ["%s_%d" % (edge, k) for k in range(self.S.edge.getLaneNumber(edge))]
        return lanes

    def fleet_observe(self, ev):
        """observe for one vehicle of the fleet."""
        self.ev = ev
        self.crossings, self.ped_signals = self.fleet[ev]
        return self.observe()

    def fleet_observe_all(self, evs):
        """fleet_observe for each of evs, one after the other, as one crossing
        (FleetObservation): the cameras' persons once (`entering` "") and the bodies of the
        vehicles that may hide them once (`footprints`); each vehicle's own part, with its
        `entering` of the cameras' persons as [(camera, index, state)] and its `vehicles` as
        indices into `footprints`."""
        t, each, cameras = self.S.simulation.getTime(), [], []
        for ev in evs:
            o = self.fleet_observe(ev)
            del o["time"]
            if o["ev"] is not None:
                cameras = self._camera_persons(t)[0]
            each.append(o)
        footprints = self._now(t).get("footprint_list", [])
        return {"time": t, "cameras": cameras, "footprints": footprints, "each": each}

    def fleet_step(self, speeds, changes=()):
        """speeds: [(vehicle id, m/s)] of the controlled vehicles; changes: the vehicles whose
        next lane change starts in this step (commit_change); sets them, advances one step
        and reports it (FleetStepped): the time, vehicles still expected, the vehicles to
        control that departed, those listed by id that were loaded and the controlled ones that
        arrived in this step, every collision of a controlled vehicle, and the controlled
        vehicles SUMO began to teleport in this step (`_teleported`)."""
        S = self.S
        for ev, v in speeds:
            S.vehicle.setSpeed(ev, v)
        for ev in changes:
            self.commit_change(ev)
        self.lateral_moves()
        S.simulationStep()
        sim = S.simulation
        ours = lambda v: v in self.fleet_ids or (self.fleet_type and S.vehicle.getTypeID(v) == self.fleet_type)
        hits = []
        collisions = sim.getCollisions()
        if collisions:
            persons = set(S.person.getIDList())
            for c in collisions:
                if c.collider in self.fleet or c.victim in self.fleet:
                    with_person = c.victim in persons or c.collider in persons
                    hits.append({"collider": c.collider, "victim": c.victim, "with_person": with_person})
        return {
            "time": sim.getTime(),
            "expected": sim.getMinExpectedNumber(),
            "departed": [v for v in sim.getDepartedIDList() if ours(v)],
            "loaded": [v for v in sim.getLoadedIDList() if v in self.fleet_ids],
            "arrived": [v for v in sim.getArrivedIDList() if v in self.fleet],
            "collisions": hits,
            "teleported": self._teleported(),
        }

    def _teleported(self):
        """The controlled vehicles SUMO began to teleport in the last step, for any reason (a
        jam, yielding or a wrong lane too long, a collision with collision.action teleport):
        `simulation.getStartingTeleportIDList`, one entry per teleport, as SUMO logs
        "Teleporting vehicle 'X'". (Its ending list is not needed: a teleported vehicle's run
        has failed however it goes on.)"""
        return [v for v in self.S.simulation.getStartingTeleportIDList() if v in self.fleet]

    # sumo-gui drawing (`goalcom sumo --gui` only): what the city knows and sends, in colour.

    def gui_setup(self, cameras, zoom):
        """cameras: [(id, x, y, range)]: each camera's coverage as a translucent polygon (type
        goalcom_camera); the view follows the EV at `zoom` (sumo-gui's percent)."""
        S = self.S
        for cid, x, y, r in cameras:
            shape = [(x + r * math.cos(2 * math.pi * k / 48), y + r * math.sin(2 * math.pi * k / 48))
                     for k in range(48)]
            S.polygon.add("coverage_" + cid, shape, (0, 114, 178, 70), fill=True,
                          polygonType="goalcom_camera", layer=-1)
        S.gui.trackVehicle("View #0", self.ev)
        S.gui.setZoom("View #0", zoom)
        self.painted = set()

    def gui_paint(self, persons, ev_rgba):
        """persons: [(SUMO person id, rgba)] of this step; a person painted at an earlier step and
        not now turns grey (unseen); the EV gets ev_rgba."""
        S = self.S
        now = set()
        alive = set(S.person.getIDList())  # a delivered report may outlive its person
        for pid, rgba in persons:
            if pid in alive:
                S.person.setColor(pid, rgba)
                now.add(pid)
        for pid in (self.painted - now) & alive:
            S.person.setColor(pid, (187, 187, 187, 255))
        self.painted = now
        S.vehicle.setColor(self.ev, ev_rgba)

    def gui_screenshot(self, path):
        """SUMO's own screenshot of the main view, taken at the end of the next step."""
        self.S.gui.screenshot("View #0", path)
