"""A one-node Slurm cluster on localhost from Debian's packages (slurm-wlm, munge), private to a test:
its munge key, slurm.conf, state and logs live in a scratch folder, its daemons (munged, slurmctld,
slurmd) run in the foreground as children of the test and are stopped when the `with` block ends,
also on a failure, SIGTERM (ctest's timeout) or SIGINT. Jobs still queued then are cancelled first.

    with SingleNodeSlurm(scratch) as slurm:
        subprocess.run(["sbatch", ...], env=slurm.env)
        slurm.wait_idle(timeout=120)

As a program, to try the scripts of `--emit slurm` on one machine (docs/RESULTS.md §10):

    python3 tests/e2e/single_node_slurm.py SCRATCH COMMAND...

starts the cluster, runs COMMAND with SLURM_CONF set (e.g. DIR/submit.sh), waits until the queue is
empty, prints the wall time from the start of COMMAND and stops the cluster.
"""
import getpass
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

DAEMONS = ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "scontrol", "scancel", "sinfo")


def missing_programs():
    """The programs a cluster needs that are not installed (empty: everything is there)."""
    found = {name: shutil.which(name) or shutil.which(name, path="/usr/sbin:/sbin") for name in DAEMONS}
    return [name for name, path in found.items() if path is None]


def program(name):
    return shutil.which(name) or shutil.which(name, path="/usr/sbin:/sbin")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def memory_mb():
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal:"):
                return int(line.split()[1]) // 1024
    return 1024


class SingleNodeSlurm:
    def __init__(self, scratch):
        self.dir = os.path.abspath(scratch)
        self.procs = []
        self.host = socket.gethostname().split(".")[0]
        self.env = dict(os.environ, SLURM_CONF=os.path.join(self.dir, "slurm.conf"))

    def __enter__(self):
        self._previous = {s: signal.signal(s, self._interrupted) for s in (signal.SIGTERM, signal.SIGINT)}
        try:
            self._start()
        except BaseException:
            self._stop()
            raise
        return self

    def __exit__(self, *exc):
        self._stop()
        for s, handler in self._previous.items():
            signal.signal(s, handler)
        return False

    @staticmethod
    def _interrupted(signum, frame):
        raise SystemExit(f"interrupted by signal {signum}: stopping the Slurm daemons")

    def _start(self):
        shutil.rmtree(self.dir, ignore_errors=True)
        munge = os.path.join(self.dir, "munge")
        for sub in ("munge/key", "munge/socket", "state", "spool", "log"):
            os.makedirs(os.path.join(self.dir, sub))
        os.chmod(os.path.join(munge, "key"), 0o700)
        key = os.path.join(munge, "key", "munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        # munged requires every folder above its socket to be searchable by all; a clone in a private
        # folder (mktemp -d makes it 0700) is not, so the socket lives in a folder of its own in /tmp.
        self.socket_dir = tempfile.mkdtemp(prefix="steadymap-munge-", dir="/tmp")
        os.chmod(self.socket_dir, 0o755)
        self.munge_socket = os.path.join(self.socket_dir, "munge.socket")
        self._spawn("munged", [program("munged"), "-F", f"--key-file={key}", f"--socket={self.munge_socket}",
                               f"--pid-file={os.path.join(munge, 'munged.pid')}", f"--log-file={os.path.join(munge, 'munged.log')}",
                               f"--seed-file={os.path.join(munge, 'munged.seed')}"])
        self._wait(lambda: os.path.exists(self.munge_socket), 20, "munged did not create its socket")
        self._write_conf()
        self._spawn("slurmctld", [program("slurmctld"), "-D", "-c", "-f", self.env["SLURM_CONF"]])
        self._spawn("slurmd", [program("slurmd"), "-D", "-N", self.host, "-f", self.env["SLURM_CONF"]])
        self._wait(lambda: self._node_state() in ("idle", "mixed", "allocated"), 60, "the node did not come up")
        # The node is the one slurm.conf describes: this host, all its CPUs.
        r = subprocess.run([program("sinfo"), "-h", "-N", "-o", "%N %c"], capture_output=True, text=True, env=self.env)
        assert r.stdout.split() == [self.host, str(os.cpu_count())], f"sinfo reports {r.stdout!r}, expected {self.host} with {os.cpu_count()} CPUs"
        assert not self.queued(), f"a new cluster's queue must be empty, found {self.queued()}"

    def _write_conf(self):
        d = self.dir
        user = getpass.getuser()
        conf = f"""# Written by tests/e2e/single_node_slurm.py: one node on localhost, private to one test.
ClusterName=steadymap-test
SlurmctldHost={self.host}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
AuthType=auth/munge
AuthInfo=socket={self.munge_socket}
CredType=cred/munge
SlurmUser={user}
SlurmdUser={user}
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/slurmctld.pid
SlurmdPidFile={d}/slurmd.pid
SlurmctldLogFile={d}/log/slurmctld.log
SlurmdLogFile={d}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
ReturnToService=2
MinJobAge=600
NodeName={self.host} NodeAddr=127.0.0.1 CPUs={os.cpu_count()} RealMemory={max(512, memory_mb() - 512)} State=UNKNOWN
PartitionName=test Nodes={self.host} Default=YES MaxTime=INFINITE State=UP
"""
        with open(self.env["SLURM_CONF"], "w") as f:
            f.write(conf)

    def _spawn(self, name, argv):
        log = open(os.path.join(self.dir, "log", name + ".out"), "w")
        self.procs.append((name, subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, env=self.env, start_new_session=True)))

    def _wait(self, condition, seconds, what):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            for name, p in self.procs:
                if p.poll() is not None:
                    raise RuntimeError(f"{name} exited with {p.returncode}:\n{self.logs()}")
            if condition():
                return
            time.sleep(0.2)
        raise RuntimeError(f"{what} within {seconds} s:\n{self.logs()}")

    def _node_state(self):
        r = subprocess.run([program("sinfo"), "-h", "-o", "%T"], capture_output=True, text=True, env=self.env)
        return r.stdout.strip() if r.returncode == 0 else ""

    def logs(self):
        out = []
        for root, _, names in os.walk(os.path.join(self.dir, "log")):
            for n in sorted(names):
                with open(os.path.join(root, n), errors="replace") as f:
                    out.append(f"--- {n}\n" + "".join(f.readlines()[-15:]))
        return "\n".join(out)

    def queued(self):
        """Job ids still in the queue (pending or running)."""
        r = subprocess.run([program("squeue"), "-h", "-o", "%i"], capture_output=True, text=True, env=self.env)
        return r.stdout.split()

    def wait_idle(self, timeout):
        """Waits until the queue is empty; raises with the daemons' logs after `timeout` seconds."""
        self._wait(lambda: not self.queued(), timeout, "the queue did not empty")

    def job_states(self, job_id):
        """The states of a job, one per task of an array (finished jobs stay known for MinJobAge)."""
        r = subprocess.run([program("scontrol"), "show", "job", str(job_id)], capture_output=True, text=True, env=self.env)
        return [word.split("=", 1)[1] for word in r.stdout.split() if word.startswith("JobState=")]

    def _stop(self):
        if any(p.poll() is None for name, p in self.procs if name == "slurmctld"):
            subprocess.run([program("scancel"), "--user", getpass.getuser()], env=self.env, capture_output=True)
            end = time.monotonic() + 30
            while self.queued() and time.monotonic() < end:
                time.sleep(0.5)
        for name, p in reversed(self.procs):  # slurmd, slurmctld, then munged
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        self.procs = []
        if getattr(self, "socket_dir", None):
            shutil.rmtree(self.socket_dir, ignore_errors=True)


def main(argv):
    if len(argv) < 3:
        sys.exit("usage: single_node_slurm.py SCRATCH COMMAND...")
    missing = missing_programs()
    if missing:
        sys.exit(f"not installed: {', '.join(missing)} (Debian: slurm-wlm munge)")
    with SingleNodeSlurm(argv[1]) as slurm:
        start = time.monotonic()
        subprocess.run(argv[2:], env=slurm.env, check=True)
        slurm.wait_idle(timeout=7 * 24 * 3600)
        print(f"queue empty {time.monotonic() - start:.1f} s after the command started")


if __name__ == "__main__":
    main(sys.argv)
