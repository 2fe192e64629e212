"""goalcom's SUMO bridge: the few SUMO calls the co-simulation makes each step, batched so
that one Rust -> Python crossing serves a whole step. The same code drives libsumo (in
process) and traci (a sumo or sumo-gui process on a loopback port): both expose one API.

Loaded by src/sumo/bridge.rs; never imported by anything else.
"""

import importlib
import math

S = None  # the libsumo or traci module
C = None  # its constants
PERSON_VARS = None
CAMERAS = []  # POI ids with a context subscription, in camera order
EV = None


def setup(module):
    """Selects the backend module ("libsumo" or "traci")."""
    global S, C, PERSON_VARS
    S = importlib.import_module(module)
    C = getattr(S, "constants")
    PERSON_VARS = [C.VAR_POSITION, C.VAR_SPEED, C.VAR_ANGLE, C.VAR_ROAD_ID]


def start_traci(argv):
    """Starts argv[0] (sumo or sumo-gui) on a free loopback port and connects to it (traci's
    own "Retrying" chatter on stdout is swallowed)."""
    import contextlib
    import io

    with contextlib.redirect_stdout(io.StringIO()):
        S.start(argv)


def version():
    return S.getVersion()[1]


def close():
    try:
        S.close()
    except Exception:
        pass


def cameras():
    """Every POI of type "camera": (id, x, y, raw range parameter)."""
    out = []
    for pid in S.poi.getIDList():
        if S.poi.getType(pid) != "camera":
            continue
        x, y = S.poi.getPosition(pid)
        out.append((pid, x, y, S.poi.getParameter(pid, "range")))
    return out


def subscribe_cameras(cams):
    """cams: [(id, range)]; subscribes to the persons within range of each camera."""
    global CAMERAS
    CAMERAS = []
    for pid, rng in cams:
        S.poi.subscribeContext(pid, C.CMD_GET_PERSON_VARIABLE, rng, PERSON_VARS)
        CAMERAS.append(pid)


def end_time():
    return S.simulation.getEndTime()


def delta_t():
    return S.simulation.getDeltaT()


def idle_step():
    """Advances one step before the EV exists. Returns (time, loaded, departed, expected)."""
    S.simulationStep()
    return (
        S.simulation.getTime(),
        EV in S.simulation.getLoadedIDList(),
        EV in S.simulation.getDepartedIDList(),
        S.simulation.getMinExpectedNumber(),
    )


def set_ev(ev):
    global EV
    EV = ev


def ev_route(radius):
    """Takes control of the EV and describes its path: the shape of the lane it can use on
    every edge of its route (internal junction lanes are bridged by straight segments).
    Returns (points, lane width of its first lane, vehicle class)."""
    S.vehicle.setSpeedMode(EV, 32)  # all checks off: the controller owns the speed
    S.vehicle.setLaneChangeMode(EV, 0)
    vclass = S.vehicle.getVehicleClass(EV)
    first = S.vehicle.getLaneID(EV)
    points = []
    width = S.lane.getWidth(first)
    for edge in S.vehicle.getRoute(EV):
        lane = None
        if first.rsplit("_", 1)[0] == edge:
            lane = first
        else:
            for i in range(S.edge.getLaneNumber(edge)):
                lid = "%s_%d" % (edge, i)
                allowed = S.lane.getAllowed(lid)
                if vclass in S.lane.getDisallowed(lid):
                    continue
                if not allowed or vclass in allowed:
                    lane = lid
                    break
            if lane is None:
                lane = "%s_0" % edge
        points.extend(S.lane.getShape(lane))
    S.vehicle.subscribeContext(EV, C.CMD_GET_PERSON_VARIABLE, radius, PERSON_VARS)
    return points, width, vclass


def _persons(results):
    out = []
    for pid, v in results.items():
        x, y = v[C.VAR_POSITION]
        speed = v[C.VAR_SPEED]
        a = math.radians(v[C.VAR_ANGLE])
        out.append((pid, x, y, speed * math.sin(a), speed * math.cos(a), v[C.VAR_ROAD_ID]))
    return out


def observe():
    """What the controller needs before it decides: (time, ev or None, cameras, near_ev).
    ev = (x, y, speed, angle); cameras = [persons per camera]; persons are
    (id, x, y, vx, vy, road id)."""
    t = S.simulation.getTime()
    if EV not in S.vehicle.getIDList():
        return t, None, [], []
    x, y = S.vehicle.getPosition(EV)
    ev = (x, y, S.vehicle.getSpeed(EV), S.vehicle.getAngle(EV))
    cams = [_persons(S.poi.getContextSubscriptionResults(c) or {}) for c in CAMERAS]
    near = _persons(S.vehicle.getContextSubscriptionResults(EV) or {})
    return t, ev, cams, near


def act(speed):
    """Sets the EV's speed (m/s) and advances one step. Returns (arrived, collisions) with
    collisions = [(collider, victim, the other party is a person)] involving the EV."""
    S.vehicle.setSpeed(EV, speed)
    S.simulationStep()
    arrived = EV in S.simulation.getArrivedIDList()
    hits = []
    collisions = S.simulation.getCollisions()
    if collisions:
        persons = set(S.person.getIDList())
        for c in collisions:
            if EV in (c.collider, c.victim):
                other = c.victim if c.collider == EV else c.collider
                hits.append((c.collider, c.victim, other in persons))
    return arrived, hits
