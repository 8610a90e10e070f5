"""What the measuring scripts share: free loopback ports, the league's server from its cache
folder, and a monitor-port client that reads the robots' torsos from full states."""
import math, os, re, socket, struct, subprocess, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# A robot's torso in a full state: its transform (SLT m0..m15, column-major), then the node that
# loads models/naobody<type>.obj with (resetMaterials matNum<N> matLeft|matRight ...); a robot
# the server gave no number keeps "matNum matTeam".
_TORSO = re.compile(r"\(SLT ([^)]*)\)\(nd TRF \(SLT [^)]*\)\(nd StaticMesh \(setVisible 1\) "
                    r"\(load models/naobody\d\.obj\) \(sSc [^)]*\)\(resetMaterials (\w+) (\w+)")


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


class Torso:
    def __init__(self, slt, num, side):
        v = [float(x) for x in slt.split()]
        self.side = side  # matLeft, matRight, or matTeam without a number
        self.unum = int(num[6:]) if len(num) > 6 and side in ("matLeft", "matRight") else 0
        self.x, self.y, self.z = v[12], v[13], v[14]
        self.yaw = math.atan2(v[5], v[4])  # the body's forward axis (SimSpark +y) is column 1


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

    def full_state(self):
        """Asks for a full state: (game time, [Torso]) from the next one."""
        self.send("(reqfullstate)")
        while True:
            m = self.recv()
            if "(RSG 0 1)" not in m: continue
            t = re.search(r"\(time ([\d.e+-]+)\)", m)
            return (float(t.group(1)) if t else 0.0), [Torso(*g) for g in _TORSO.findall(m)]
