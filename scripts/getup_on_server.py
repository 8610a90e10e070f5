#!/usr/bin/env python3
"""Knocks strider-agent over on a server, as a user would, and times its get-up from outside.

For each side in --sides (default front back left right) it starts --sessions fresh sync-mode
servers (rcssserver3d-sync, built by scripts/build-rcssserver3d.sh, or strider-sim --sync), each
with one strider-agent (--steer-port 0 and the given agent flags) as player 1, placed by the
trainer, standing SETTLE_S, then PlayOn. In each session it asks for --falls deliberate falls
("fall SIDE" over the agent's UDP steering), one after the other, optionally while walking
("walk 1 0 0", --walking). The monitor follows the torso:
  down      the torso below DOWN_Z (0.2 m); how it lies, LAY_AFTER_S (0.3 s) later: face down /
            up by the torso's forward axis, else on a side;
  stood up  the torso above UP_Z (0.28 m) with its up axis within 25 deg of vertical, and still so
            STAY_S (2 s) later; the time to stand runs from down to the start of that stretch;
  failed    not stood up within TIMEOUT_S (15 s) of going down.

  scripts/getup_on_server.py [--server rcssserver3d|strider-sim] [--sides front back ...]
      [--sessions N] [--falls K] [--walking] [--out DIR] -- AGENT FLAGS
Writes DIR/getup.csv (one row per fall) and prints per side the falls, the stand-ups, the success
rate and the mean and longest time to stand.
"""
import csv, math, os, sys

from simspark_monitor import Session, player, session_parser

DOWN_Z, UP_Z, UP_COS = 0.2, 0.28, math.cos(math.radians(25))
STAY_S, TIMEOUT_S, WAIT_DOWN_S = 2.0, 15.0, 5.0
LAY_AFTER_S = 0.3  # how it lies, read this long after going down (before the get-up moves it)


def lying(p):
    if p.forward_z < -0.5: return "front"
    if p.forward_z > 0.5: return "back"
    return "side"


def one_fall(s, side, walking):
    """One deliberate fall and what came of it (a dict), the robot standing again or not."""
    if walking:
        s.steer("walk 1 0 0")
        t0, _ = player(s.mon)
        while player(s.mon)[0] - t0 < 2.0: pass
    s.steer(f"fall {side}")
    t0, p = player(s.mon)
    t = t0  # (already down: the walk fell before the fall was asked for)
    while p.z >= DOWN_Z:
        t, p = player(s.mon)
        if t - t0 > WAIT_DOWN_S: return dict(fell=False, lay="", stood=False, time_to_stand=float("nan"))
    t_down = t
    lay = None
    up_since = None
    while True:
        t, p = player(s.mon)
        if lay is None and t - t_down >= LAY_AFTER_S: lay = lying(p)
        up = p.z > UP_Z and p.up_z > UP_COS
        if up and up_since is None: up_since = t
        if not up: up_since = None
        if up_since is not None and t - up_since >= STAY_S:
            if walking: s.steer("stop")
            return dict(fell=True, lay=lay or lying(p), stood=True, time_to_stand=up_since - t_down)
        if t - t_down > TIMEOUT_S: return dict(fell=True, lay=lay or lying(p), stood=False, time_to_stand=float("nan"))


def main():
    ap, own, agent_flags = session_parser(__doc__)
    ap.add_argument("--sides", nargs="+", default=["front", "back", "left", "right"],
                    choices=["front", "back", "left", "right"])
    ap.add_argument("--sessions", type=int, default=5)
    ap.add_argument("--falls", type=int, default=10, help="falls per session")
    ap.add_argument("--walking", action="store_true", help="walk forward 2 s before each fall")
    ap.add_argument("--out", default="runs/getup_on_server")
    a = ap.parse_args(own)
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for side in a.sides:
        for k in range(a.sessions):
            s = Session(a.server, a.agent, ["--steer-port", "0"] + agent_flags, os.path.join(a.out, "logs", f"{side}_{k}"),
                        a.config)
            try:
                s.place(-5.0 + 2.0 * k, -4.0 + 2.0 * a.sides.index(side), 0.0)
                s.kick_off(a.settle_s)
                for i in range(a.falls):
                    r = one_fall(s, side, a.walking)
                    r.update(side=side, session=k, fall=i)
                    rows.append(r)
                    print(f"{side} session {k} fall {i}: " + (
                        "no fall" if not r["fell"] else f"lay {r['lay']}, " +
                        (f"up after {r['time_to_stand']:.2f} s" if r["stood"] else "not up")), flush=True)
                    if r["fell"] and not r["stood"]: break  # a robot that stays down ends its session
            finally:
                s.close()
    with open(os.path.join(a.out, "getup.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["side", "session", "fall", "fell", "lay", "stood", "time_to_stand"])
        w.writeheader()
        for r in rows: w.writerow(r)
    print(f"{'side':6} {'falls':>5} {'up':>4} {'rate':>6} {'mean s':>7} {'max s':>6}")
    for side in a.sides:
        fell = [r for r in rows if r["side"] == side and r["fell"]]
        up = [r["time_to_stand"] for r in fell if r["stood"]]
        print(f"{side:6} {len(fell):5d} {len(up):4d} {100.0 * len(up) / max(1, len(fell)):5.1f}% "
              f"{(sum(up) / len(up)) if up else 0.0:7.2f} {max(up) if up else 0.0:6.2f}")
    print("table:", os.path.join(a.out, "getup.csv"))


if __name__ == "__main__":
    main()
