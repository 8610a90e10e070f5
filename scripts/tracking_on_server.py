#!/usr/bin/env python3
"""Measures how well strider-agent tracks the ball and the other players on a server, against the
monitor's ground truth.

It starts a fresh sync-mode server (rcssserver3d-sync, built by scripts/build-rcssserver3d.sh, or
strider-sim --sync) with strider-agent as player 1 of team Strider (--steer-port 0 --log-dir, and
the given agent flags), a teammate (Strider 2) and two opponents (Rival 3 and 7) that stand where
the trainer puts them. Player 1 is put at the centre of its half; after SETTLE_S and PlayOn it
walks a seeded course (straight, turning, sideways, standing) for --minutes; every MOVE_EVERY_S
the trainer puts the three others at new random spots 1-RADIUS_M from player 1, and every
KICK_EVERY_S it rolls the ball at 0.5-1.5 m/s (from where it lies, or put 0.5-3 m from player 1
when it lies farther than RADIUS_M; never towards a goal from within 5 m of it; a goal or a
ball out is played on). The monitor's ball and torsos are sampled as often as the script keeps
up with the server (a full state per sample); the agent's DIR/agent/agent.csv has its estimates
every cycle; the two are joined on the game time.

Reported, over the samples of PlayOn with player 1 localised and walking:
  ball     the error of the estimate while the agent has one (and of those seen in the last
           0.5 s), and the share of samples it has one;
  players  the error of each known player's estimate against that robot's torso (ground
           point), the share of the others' samples known, and the known entries that name a
           robot that is not there (a teammate taken for an opponent, a wrong number).
An estimate last updated before the trainer teleported its object (the ball put elsewhere, a
player moved), or within TELEPORT_MARGIN_S after (the command takes a cycle or two to act and a
See is taken every third cycle), is left out: nothing in a game moves so.

  scripts/tracking_on_server.py [--server rcssserver3d|strider-sim] [--minutes M] [--seed S]
      [--out DIR] -- AGENT FLAGS
Writes DIR/truth.csv, DIR/agent/agent.csv, DIR/errors.csv and, with /usr/bin/python3 and
matplotlib, DIR/tracking.png (the error histograms).
"""
import csv, math, os, random, subprocess, sys

from localization_on_server import CourseSteering, course
from simspark_monitor import ROOT, Session, player, session_parser

OTHERS = [(2, "Strider", "matLeft", "Left"), (3, "Rival", "matRight", "Right"), (7, "Rival", "matRight", "Right")]
MOVE_EVERY_S, KICK_EVERY_S, RADIUS_M = 20.0, 8.0, 4.0
TELEPORT_MARGIN_S = 0.2  # a See taken this long after a trainer command may still show the old place


def main():
    ap, own, agent_flags = session_parser(__doc__)
    ap.add_argument("--minutes", type=float, default=3.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="runs/tracking_on_server")
    ap.add_argument("--analyse", action="store_true", help="only join and report an earlier run in --out")
    a = ap.parse_args(own)
    if a.analyse:
        return analyse(a.out)
    os.makedirs(a.out, exist_ok=True)
    rng = random.Random(a.seed)
    s = Session(a.server, a.agent, ["--steer-port", "0", "--log-dir", os.path.join(a.out, "agent")] + agent_flags,
                os.path.join(a.out, "logs"), a.config)
    truth = []
    try:
        for unum, team, side, _ in OTHERS:
            s.add_agent(a.agent, unum, team, side, config=a.config)
        s.place(-7.0, 0.0, 0.0)
        s.kick_off(a.settle_s)
        steering = CourseSteering(s, course(rng, a.minutes, 0.0), a.minutes)
        t0, _ = player(s.mon)
        next_move, next_kick, last_t = 0.0, 2.0, t0
        while True:
            t, robots = s.mon.full_state()
            me = next((r for r in robots if r.unum == 1 and r.side == "matLeft"), None)
            if me is not None and s.mon.ball is not None:
                row = [t, s.mon.ball[0], s.mon.ball[1], 0, 0]
                for unum, _, side, _ in OTHERS:
                    o = next((r for r in robots if r.unum == unum and r.side == side), None)
                    row += [o.x, o.y] if o else [math.nan, math.nan]
                if t - t0 >= next_move:  # the others to new spots around player 1
                    for unum, _, _, team in OTHERS:
                        d, b = rng.uniform(1.0, RADIUS_M), rng.uniform(-math.pi, math.pi)
                        s.mon.send(f"(agent (unum {unum}) (team {team}) (move {me.x + d * math.cos(b):.3f} "
                                   f"{me.y + d * math.sin(b):.3f} 0.385 {rng.uniform(-180, 180):.1f}))")
                    next_move += MOVE_EVERY_S
                    row[4] = 1
                if t - t0 >= next_kick:  # the ball rolls (put near player 1 first when it lies far)
                    bx, by = s.mon.ball[0], s.mon.ball[1]
                    if math.hypot(bx - me.x, by - me.y) > RADIUS_M or abs(bx) > 14.0 or abs(by) > 9.5:
                        d, b = rng.uniform(0.5, 3.0), rng.uniform(-math.pi, math.pi)
                        bx, by = max(-13.0, min(13.0, me.x + d * math.cos(b))), max(-9.0, min(9.0, me.y + d * math.sin(b)))
                        row[3] = 1
                    v, h = rng.uniform(0.5, 1.5), rng.uniform(-math.pi, math.pi)
                    if abs(bx) > 10.0 and math.cos(h) * bx > 0.0: h = math.pi - h  # not towards the near goal
                    s.mon.send(f"(ball (pos {bx:.3f} {by:.3f} 0.042) (vel {v * math.cos(h):.3f} {v * math.sin(h):.3f} 0))")
                    next_kick += KICK_EVERY_S
                truth.append(row)
            if int(t / 1.0) != int(last_t / 1.0): s.mon.send("(playMode PlayOn)")  # play on after a goal or an out
            if steering.step(t - t0): break
            last_t = t
    finally:
        s.close()
    with open(os.path.join(a.out, "truth.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["game_time_s", "ball_x_m", "ball_y_m", "ball_put", "players_moved"] +
                   [f"{c}{u}_{x}_m" for u, _, side, _ in OTHERS
                                                               for c in ["t" if side == "matLeft" else "o"] for x in "xy"])
        w.writerows(truth)
    return analyse(a.out)


def analyse(out):
    """Joins DIR/truth.csv and DIR/agent/agent.csv on the game time: DIR/errors.csv, the figures, the plot."""
    truth = list(csv.DictReader(open(os.path.join(out, "truth.csv"))))
    rows = list(csv.DictReader(open(os.path.join(out, "agent", "agent.csv"))))
    by_time = {round(float(r["game_time_s"]) / 0.02): r for r in rows if r["play_mode"] == "PlayOn"}
    keys = [k[:-4] for k in truth[0] if k.endswith("_x_m") and k != "ball_x_m"]  # t2, o3, o7
    t0 = float(truth[0]["game_time_s"])
    ball, ball_recent, players, players_recent = [], [], [], []
    cycles = ball_known = player_cycles = player_known = wrong = 0
    ball_put = moved = -1e9
    for tr in truth:
        t = float(tr["game_time_s"])
        if tr["ball_put"] == "1": ball_put = t
        if tr["players_moved"] == "1": moved = t
        r = by_time.get(round(t / 0.02))
        if r is None or t - t0 < 2.0 or r["localised"] != "1" or r["motion"] != "walk": continue
        cycles += 1
        if r["ball_known"] == "1":
            ball_known += 1
            if float(r["ball_age_s"]) < t - ball_put - TELEPORT_MARGIN_S:  # seen since the ball was put there
                e = math.hypot(float(r["ball_x_m"]) - float(tr["ball_x_m"]), float(r["ball_y_m"]) - float(tr["ball_y_m"]))
                ball.append((t - t0, e))
                if float(r["ball_age_s"]) <= 0.5: ball_recent.append(e)
        seen = {}
        for item in (r["players"] or "").split():
            name, x, y, age = item.split(":")
            seen[name] = (float(x), float(y), float(age))
        for key in keys:
            tx, ty = float(tr[key + "_x_m"]), float(tr[key + "_y_m"])
            if math.isnan(tx): continue
            player_cycles += 1
            if key in seen:
                player_known += 1
                if seen[key][2] < t - moved - TELEPORT_MARGIN_S:
                    players.append((t - t0, key, math.hypot(seen[key][0] - tx, seen[key][1] - ty)))
                    if seen[key][2] <= 0.5: players_recent.append(players[-1][2])
        wrong += sum(1 for name in seen if name not in keys)
    with open(os.path.join(out, "errors.csv"), "w", newline="") as f:
        w = csv.writer(f); w.writerow(["t_s", "what", "error_m"])
        w.writerows([(t, "ball", e) for t, e in ball] + players)
    if not cycles:
        print("no localised walking cycles to compare"); return 1

    def q(v, f):
        v = sorted(v); return v[int(f * (len(v) - 1))] if v else float("nan")
    be, pe = [e for _, e in ball], [e for *_, e in players]
    print(f"{cycles} samples compared ({len(truth)} taken, {len(rows)} agent cycles logged)")
    print(f"ball: known in {100.0 * ball_known / cycles:.0f} % of them; error median {q(be, .5):.3f} m, "
          f"95th percentile {q(be, .95):.3f} m; seen within 0.5 s: median {q(ball_recent, .5):.3f} m, "
          f"95th percentile {q(ball_recent, .95):.3f} m")
    print(f"players: known in {100.0 * player_known / max(1, player_cycles):.0f} % of the others' cycles; error median "
          f"{q(pe, .5):.3f} m, 95th percentile {q(pe, .95):.3f} m; seen within 0.5 s: median {q(players_recent, .5):.3f} m, "
          f"95th percentile {q(players_recent, .95):.3f} m; entries naming no robot there: {wrong}")
    if os.path.exists("/usr/bin/python3"):
        subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts/plot_tracking.py"), out], check=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
