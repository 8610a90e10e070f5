#!/usr/bin/env python3
"""Checks strider-agent --roboviz on a server: what RoboViz would receive, read back and compared
with the monitor's ground truth.

It starts a fresh sync-mode server (rcssserver3d-sync, built by scripts/build-rcssserver3d.sh, or
strider-sim --sync) with one strider-agent --roboviz 127.0.0.1:PORT --walk VX VY TURN (and the
given agent flags) as player 1, listens on PORT as RoboViz does, and after SETTLE_S starts the game
for --seconds of game time, the trainer having moved it to --start first. Every datagram is parsed by the protocol (numbers of 6 ASCII
characters, colours as bytes, NUL-ended group names); per frame (the commands up to the swap of the
skill group) it takes the pose circle, the support sole and the annotation, and compares the pose
circle with the torso of the monitor's update of the same moment.

  scripts/roboviz_on_server.py [--server rcssserver3d|strider-sim] [--seconds S] [--walk VX VY TURN]
      [--start X Y] [--out DIR] -- AGENT FLAGS
Writes DIR/frames.csv and DIR/roboviz.png (the drawn soles and pose against the true path); prints
the frame count, the commands per frame and the pose circle's distance from the true torso.
"""
import csv, math, os, socket, statistics, sys

from simspark_monitor import ROOT, Session, free_port, player, session_parser


def read_commands(d):
    """The draw commands of one datagram: (kind, shape, numbers, colour bytes, text, group)."""
    out, i = [], 0
    def num():
        nonlocal i
        v = float(d[i:i + 6].decode()); i += 6; return v
    def text():
        nonlocal i
        j = d.index(b"\0", i); s = d[i:j].decode(); i = j + 1; return s
    while i < len(d):
        kind, shape = d[i], d[i + 1]; i += 2
        if (kind, shape) == (0, 0):
            out.append((0, 0, [], [], "", text())); continue
        if kind == 1 and shape == 4:
            n = d[i]; colour = list(d[i + 1:i + 5]); i += 5
            nums = [num() for _ in range(3 * n)]
            out.append((1, 4, nums, colour, "", text())); continue
        count = {(1, 0): 4, (1, 1): 7, (1, 2): 4, (1, 3): 4, (2, 0): 3}[(kind, shape)]
        nums = [num() for _ in range(count)]
        colour = list(d[i:i + 3]); i += 3
        label = text() if kind == 2 else ""
        out.append((kind, shape, nums, colour, label, text()))
    return out


def main():
    ap, own, agent_flags = session_parser(__doc__)
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--walk", type=float, nargs=3, default=[1.0, 0.0, 0.3])
    ap.add_argument("--start", type=float, nargs=2, default=[-7.0, 0.0],
                    help="the trainer moves the robot here before the kick-off (its beam pose is by its own goal)")
    ap.add_argument("--out", default="runs/roboviz_on_server")
    a = ap.parse_args(own)
    os.makedirs(a.out, exist_ok=True)
    port = free_port()
    rv = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rv.bind(("127.0.0.1", port))
    rv.setblocking(False)
    flags = ["--roboviz", f"127.0.0.1:{port}", "--walk", *[f"{v:g}" for v in a.walk]] + agent_flags
    s = Session(a.server, a.agent, flags, os.path.join(a.out, "logs"), a.config)
    rows, frame, datagrams, commands = [], [], 0, []
    try:
        s.place(a.start[0], a.start[1], 0.0)
        s.kick_off(a.settle_s)
        t0, _ = player(s.mon)
        t, p = t0, None
        while t - t0 < a.seconds:
            t, p = player(s.mon)
            while True:
                try: d = rv.recv(65536)
                except BlockingIOError: break
                datagrams += 1
                frame += read_commands(d)
                if frame and frame[-1][0] == 0 and frame[-1][5].endswith(".skill"):
                    pose = next((c for c in frame if c[:2] == (1, 0) and c[2][2] == 0.15), None)
                    sole = next((c for c in frame if c[:2] == (1, 4) and c[3][:3] == [40, 200, 40]), None)
                    note = next((c for c in frame if c[0] == 2), None)
                    row = dict(t=t - t0, commands=len(frame), true_x=p.x, true_y=p.y)
                    if pose: row.update(pose_x=pose[2][0], pose_y=pose[2][1], pose_error_m=math.hypot(pose[2][0] - p.x, pose[2][1] - p.y))
                    if sole:
                        xs, ys = sole[2][0::3], sole[2][1::3]
                        row.update(sole_x=sum(xs) / len(xs), sole_y=sum(ys) / len(ys))
                    if note: row["annotation"] = note[4]
                    rows.append(row)
                    commands.append(len(frame))
                    frame = []
    finally:
        s.close()
    with open(os.path.join(a.out, "frames.csv"), "w", newline="") as f:
        keys = ["t", "commands", "true_x", "true_y", "pose_x", "pose_y", "pose_error_m", "sole_x", "sole_y", "annotation"]
        w = csv.DictWriter(f, fieldnames=keys); w.writeheader(); w.writerows(rows)
    errors = sorted(r["pose_error_m"] for r in rows if "pose_error_m" in r)
    if not rows:
        print("no frame arrived"); return 1
    print(f"{datagrams} datagrams, {len(rows)} frames in {a.seconds:g} s of game time; "
          f"{statistics.median(commands):.0f} commands per frame")
    if errors:
        print(f"pose circle against the monitor's torso: median {statistics.median(errors):.3f} m, "
              f"95th percentile {errors[int(0.95 * (len(errors) - 1))]:.3f} m")
    print(f"last annotation: {rows[-1].get('annotation')}")
    try:
        sys.path.insert(0, "/usr/lib/python3/dist-packages")
        import matplotlib; matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 5))
        ax.plot([r["true_x"] for r in rows], [r["true_y"] for r in rows], "k-", lw=1, zorder=3, label="torso (monitor)")
        ax.plot([r["pose_x"] for r in rows if "pose_x" in r], [r["pose_y"] for r in rows if "pose_x" in r], "c--", lw=1,
                label="pose circle (drawn)")
        ax.plot([r["sole_x"] for r in rows if "sole_x" in r], [r["sole_y"] for r in rows if "sole_x" in r], "g.", ms=3,
                label="support sole (drawn)")
        ax.set_aspect("equal"); ax.set_xlabel("x (m)"); ax.set_ylabel("y (m)"); ax.legend(); ax.grid(alpha=0.3)
        ax.set_title("strider-agent --roboviz on " + a.server)
        fig.savefig(os.path.join(a.out, "roboviz.png"), dpi=110, bbox_inches="tight")
        print("plot:", os.path.join(a.out, "roboviz.png"))
    except ImportError:
        print("no matplotlib: run with /usr/bin/python3 for the plot")
    return 0


if __name__ == "__main__":
    sys.exit(main())
