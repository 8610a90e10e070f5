"""What the measuring scripts share: free loopback ports, the league's server from its cache
folder, and a monitor-port client that reads the robots' torsos and the ball from full states."""
import argparse, math, os, re, socket, struct, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# A robot's torso in a full state: its transform (SLT m0..m15, column-major), then the node that
# loads models/naobody<type>.obj with (resetMaterials matNum<N> matLeft|matRight ...); a robot
# the server gave no number keeps "matNum matTeam".
_TORSO = re.compile(r"\(SLT ([^)]*)\)\(nd TRF \(SLT [^)]*\)\(nd StaticMesh \(setVisible 1\) "
                    r"\(load models/naobody\d\.obj\) \(sSc [^)]*\)\(resetMaterials (\w+) (\w+)")


# The ball: a top-level transform whose mesh is models/soccerball.obj.
_BALL = re.compile(r"\(SLT ([^)]*)\)\(nd StaticMesh \(setVisible \d\) \(load models/soccerball\.obj\)")


def free_port():
    s = socket.socket(); s.bind(("127.0.0.1", 0)); p = s.getsockname()[1]; s.close(); return p


def wait_for_port(port, timeout_s=30.0):
    """Until something accepts on the loopback port (the connection is closed again)."""
    end = time.time() + timeout_s
    while time.time() < end:
        try:
            socket.create_connection(("127.0.0.1", port)).close(); return
        except OSError:
            time.sleep(0.05)
    raise RuntimeError(f"nothing listens on 127.0.0.1:{port}")


def rcssserver3d_prefix():
    """The server's install folder (scripts/build-rcssserver3d.sh builds it when missing)."""
    return subprocess.run([os.path.join(ROOT, "scripts/build-rcssserver3d.sh")], check=True,
                          capture_output=True, text=True).stdout.strip()


def start_server(server, agent_port, monitor_port, log):
    """A sync-mode server (rcssserver3d-sync without beam noise, or strider-sim without noise) on
    the given ports, its output to the file log; the process."""
    if server == "rcssserver3d":
        cmd = [os.path.join(rcssserver3d_prefix(), "bin/rcssserver3d-sync"), "--agent-port", str(agent_port),
               "--server-port", str(monitor_port)]
        env = dict(os.environ, SIMSPARK_NO_BEAM_NOISE="1", SIMSPARK_MONITOR_STEP="0.02")
    else:
        cmd = [os.path.join(ROOT, "build/release/src/apps/sim/strider-sim"), "--sync", "--no-noise",
               "--agent-port", str(agent_port), "--server-port", str(monitor_port)]
        env = dict(os.environ)
    return subprocess.Popen(cmd, env=env, stdout=open(log, "w"), stderr=subprocess.STDOUT)


class Torso:
    def __init__(self, slt, num, side):
        v = [float(x) for x in slt.split()]
        self.side = side  # matLeft, matRight, or matTeam without a number
        self.unum = int(num[6:]) if len(num) > 6 and side in ("matLeft", "matRight") else 0
        self.x, self.y, self.z = v[12], v[13], v[14]
        self.yaw = math.atan2(v[5], v[4])  # the body's forward axis (SimSpark +y) is column 1
        self.forward_z, self.up_z = v[6], v[10]  # z of the forward axis (column 1) and of the up axis (column 2)


class Monitor:
    def __init__(self, port):
        wait_for_port(port)
        self.s = socket.create_connection(("127.0.0.1", port)); self.buf = b""

    def send(self, m):
        b = m.encode(); self.s.sendall(struct.pack(">I", len(b)) + b)

    def recv(self, timeout_s=30.0):
        self.s.settimeout(timeout_s)
        while True:
            if len(self.buf) >= 4:
                n = struct.unpack(">I", self.buf[:4])[0]
                if len(self.buf) >= 4 + n:
                    m = self.buf[4:4 + n]; self.buf = self.buf[4 + n:]; return m.decode(errors="replace")
            d = self.s.recv(1 << 20)
            if not d: raise RuntimeError("monitor closed")
            self.buf += d

    def full_state(self, on_message=None):
        """Asks for a full state: (game time, [Torso]) from the next one; self.ball is then its ball (x, y, z).
        on_message, if given, sees every message read on the way (updates carry the game's header fields)."""
        self.send("(reqfullstate)")
        while True:
            m = self.recv()
            if on_message: on_message(m)
            if "(RSG 0 1)" not in m: continue
            t = re.search(r"\(time ([\d.e+-]+)\)", m)
            b = _BALL.search(m)
            self.ball = tuple(float(x) for x in b.group(1).split()[12:15]) if b else None
            return (float(t.group(1)) if t else 0.0), [Torso(*g) for g in _TORSO.findall(m)]


def split_agent_flags(argv):
    """A measuring script's own arguments and, after "--", the agent's flags."""
    if "--" not in argv: return argv, []
    i = argv.index("--")
    return argv[:i], argv[i + 1:]


def session_parser(doc):
    """A measuring script's argument parser (its docstring as help, the Session's arguments), its own
    arguments and, after "--", the agent's flags: (parser, own, agent_flags)."""
    own, agent_flags = split_agent_flags(sys.argv[1:])
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_session_arguments(ap)
    return ap, own, agent_flags


def add_session_arguments(ap):
    """The arguments every measuring script's Session takes: server, agent binary, its config, settle time."""
    ap.add_argument("--server", choices=["rcssserver3d", "strider-sim"], default="rcssserver3d")
    ap.add_argument("--settle-s", type=float, default=3.0)
    ap.add_argument("--agent", default=os.path.join(ROOT, "build/release/src/apps/agent/strider-agent"))
    ap.add_argument("--config", default=os.path.join(ROOT, "config/agent.yaml"))


def player(mon, unum=1, side="matLeft"):
    """Game time and one player's torso (None before the server has numbered it)."""
    t, robots = mon.full_state()
    return t, next((r for r in robots if r.unum == unum and r.side == side), None)


class Session:
    """A fresh sync-mode server (rcssserver3d-sync or strider-sim) on free loopback ports and one
    strider-agent as player 1 with the given flags, until it is numbered; close() ends both.
    steer_port is the agent's steering port when its flags ask for one (--steer-port 0)."""

    def __init__(self, server, agent, agent_flags, log_dir, config=None):
        os.makedirs(log_dir, exist_ok=True)
        self.agent_port, self.monitor_port = free_port(), free_port()
        self.server = start_server(server, self.agent_port, self.monitor_port, os.path.join(log_dir, "server.log"))
        self.agent = None
        self.others = []  # add_agent's
        self.log_dir = log_dir
        self.agent_log = os.path.join(log_dir, "agent.log")
        try:
            self.mon = Monitor(self.monitor_port)
            wait_for_port(self.agent_port)
            self.agent = subprocess.Popen([agent, "--sync", "--port", str(self.agent_port), "--unum", "1", "--config",
                                           config or os.path.join(ROOT, "config/agent.yaml")] + agent_flags,
                                          stdout=open(self.agent_log, "w"), stderr=subprocess.STDOUT)
            while player(self.mon)[1] is None:  # numbered: the monitor shows matNum1
                if self.agent.poll() is not None:
                    raise RuntimeError("the agent ended: " + open(self.agent_log).read())
            self.steer_port = None
            if "--steer-port" in agent_flags:
                end = time.time() + 10.0
                while self.steer_port is None and time.time() < end:
                    m = re.search(r"steering on udp [\d.]+:(\d+)", open(self.agent_log).read())
                    if m: self.steer_port = int(m.group(1))
                    else: time.sleep(0.01)
                if self.steer_port is None: raise RuntimeError("the agent printed no steering port")
                self.udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        except Exception:
            self.close()
            raise

    def add_agent(self, agent, unum, team, side, agent_flags=(), config=None):
        """Another strider-agent (sync mode) as player unum of team; until the monitor shows it numbered on side
        (matLeft or matRight)."""
        log = os.path.join(self.log_dir, f"agent_{team}_{unum}.log")
        p = subprocess.Popen([agent, "--sync", "--port", str(self.agent_port), "--unum", str(unum), "--team", team,
                              "--config", config or os.path.join(ROOT, "config/agent.yaml")] + list(agent_flags),
                             stdout=open(log, "w"), stderr=subprocess.STDOUT)
        self.others.append(p)
        while player(self.mon, unum, side)[1] is None:
            if p.poll() is not None: raise RuntimeError("an agent ended: " + open(log).read())

    def kick_off(self, settle_s):
        """The robots stand settle_s (monitor cycles), then the trainer starts the game (PlayOn)."""
        for _ in range(int(settle_s / 0.02)): player(self.mon)
        self.mon.send("(playMode PlayOn)")

    def steer(self, text):
        self.udp.sendto(text.encode(), ("127.0.0.1", self.steer_port))

    def place(self, x, y, yaw, cycles=10):
        """The trainer's move (BeforeKickOff): torso at (x, y), facing yaw (0: +x), repeated over a few cycles."""
        for _ in range(cycles):
            self.mon.send(f"(agent (unum 1) (team Left) (move {x:.4f} {y:.4f} 0.385 {math.degrees(yaw) - 90.0:.3f}))")
            player(self.mon)

    def close(self):
        for a in [self.agent] + self.others:
            if a and a.poll() is None:
                a.terminate()
                try: a.wait(5)
                except subprocess.TimeoutExpired: a.kill()
        try: self.mon.send("(killsim)")
        except Exception: pass
        try: self.server.wait(3)
        except subprocess.TimeoutExpired:
            self.server.send_signal(2)
            try: self.server.wait(3)
            except subprocess.TimeoutExpired: self.server.kill()
