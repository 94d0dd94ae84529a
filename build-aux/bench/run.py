#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# The benchmark driver (build-aux/dev bench): runs Broome and its peers in the same run on the
# same inputs, prints the table (figure, Broome, each peer, ratio, goal, met?) and writes it to
# BUILDDIR/bench.json and BUILDDIR/bench.md. Nothing here fails on a figure.
# Usage: run.py SRCDIR BUILDDIR [--only=1,2,3,4,5] [--no-blender] [--merge]
# (--merge keeps the rows of the figures not run from the last bench.json)
import json
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

SRC, BUILD = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
OPTS = sys.argv[3:]
ONLY = next((o.split("=", 1)[1].split(",") for o in OPTS if o.startswith("--only=")),
            ["1", "2", "3", "4", "5"])
WORK = os.path.join(BUILD, "bench")
BENCH = os.path.join(SRC, "build-aux", "bench")
NODE = os.path.join(BENCH, "node")
BROOME = os.path.join(BUILD, "src", "ui", "broome")
ROWS = []


def note(msg):
    print(f"bench: {msg}", file=sys.stderr, flush=True)


def row(figure, unit, broome, peers=None, ratio=None, goal="", met=None, detail=""):
    """One line of the table. peers: {name: value}; ratio: text; met: True/False/None."""
    ROWS.append({"figure": figure, "unit": unit, "broome": broome, "peers": peers or {},
                 "ratio": ratio, "goal": goal, "met": met, "detail": detail})


def run_timed(argv, env=None, timeout=None, stdout=subprocess.DEVNULL):
    """Whole-process wall and CPU (user + system of the child and its threads) seconds and
    peak resident memory in KiB, from wait4."""
    t0 = time.monotonic()
    proc = subprocess.Popen(argv, stdout=stdout, stderr=subprocess.PIPE, env=env)
    try:
        _, status, usage = os.wait4(proc.pid, 0)
    except BaseException:
        proc.kill()
        raise
    wall = time.monotonic() - t0
    err = proc.stderr.read().decode(errors="replace")
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise RuntimeError(f"{argv[0]} exited {proc.returncode}: {err[-2000:]}")
    return {"wall": wall, "cpu": usage.ru_utime + usage.ru_stime, "rss_kib": usage.ru_maxrss}


def median_runs(argv, n, **kw):
    runs = [run_timed(argv, **kw) for _ in range(n)]
    return {k: statistics.median(r[k] for r in runs) for k in runs[0]}


def fmt(v, digits=3):
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    if v == 0:
        return "0"
    if abs(v) >= 1000:
        return f"{v:.0f}"
    return f"{v:.{digits}g}"


def gen(name, joints, frames, fps, seed):
    path = os.path.join(WORK, name)
    if not os.path.exists(path):
        subprocess.run([sys.executable, os.path.join(BENCH, "gen-mocap.py"), path, str(joints),
                        str(frames), str(fps), str(seed)], check=True)
    return path


# ---- figure 1: pose sampling -------------------------------------------------------------

def figure1():
    note("figure 1: pose sampling (bench-sample, three.js AnimationMixer, gl-matrix)")
    out = os.path.join(WORK, "sample.json")
    prefix = os.path.join(WORK, "clip")
    subprocess.run([os.path.join(BUILD, "tests", "bench", "bench-sample"), f"--json={out}",
                    f"--write-clip={prefix}"], check=True)
    ours = {(c["bones"], c["interp"]): c for c in json.load(open(out))["cases"]}
    three = {}
    text = subprocess.run(["node", os.path.join(NODE, "three-sample.mjs"), prefix + "-100.json",
                           prefix + "-1000.json"], check=True, capture_output=True,
                          text=True).stdout
    for line in text.splitlines():
        r = json.loads(line)
        three[r["bones"]] = r
    goals = {(100, "forward"): 0.8, (100, "random"): 3.0, (1000, "forward"): 8.0}
    for bones in (100, 1000):
        for interp in ("slerp", "hold", "cubic"):
            for mode in ("forward", "random"):
                b = ours[(bones, interp)][f"{mode}_us"]
                t = three[bones].get(interp, {}).get(f"{mode}_us")
                goal = goals.get((bones, mode)) if interp == "slerp" else None
                ratio = t / b if t else None
                met = None
                gtext = ""
                if goal is not None:
                    err = ours[(bones, interp)]["max_error_rad"]
                    met = b <= goal and err <= 2e-5
                    gtext = f"<= {goal} us, err <= 2e-5 rad"
                    if bones == 100 and mode == "forward":
                        met = met and ratio is not None and ratio >= 10
                        gtext += ", >= 10x three.js"
                detail = ("local transforms only (b_sample_clip_local; three.js: "
                          "AnimationMixer.update/setTime without updateMatrixWorld)")
                if interp == "cubic":
                    detail += "; three.js has no cubic for quaternion tracks"
                if mode == "forward":
                    detail += (f"; the cursor keeps segment constants once a track is played "
                               f"again, the first pass with a new cursor: "
                               f"{fmt(ours[(bones, interp)]['first_pass_us'])} us/pose")
                else:
                    detail += "; seeks after forward passes (the cursor's segment tables made)"
                row(f"1. pose {bones} bones {interp} {mode}", "us/pose", b,
                    {"three.js": t if t else ("n/a" if interp == "cubic" else None)},
                    f"{ratio:.1f}x" if ratio else None, gtext, met, detail)
        w = ours[(bones, "slerp")]["world_us"]
        tw = three[bones]["slerp"].get("world_us")
        row(f"1. world transforms, {bones} bones", "us/pose", w, {"three.js": tw},
            f"{tw / w:.1f}x" if tw else None, "", None,
            "b_pose_compute_world alone (three.js: scene.updateMatrixWorld), not in the rows "
            "above; b_sample_clip = b_sample_clip_local + this")
    for bones in (100, 1000):
        err = ours[(bones, "slerp")]["max_error_rad"]
        row(f"1. slerp error vs exact, {bones} bones", "rad", err,
            {"three.js": three[bones]["slerp"]["max_error_rad"]}, None, "<= 2e-5", err <= 2e-5)
    # slerp per call: bench-rotation (issue 2) for Broome and graphene, gl-matrix in Node.
    rot = subprocess.run([os.path.join(BUILD, "tests", "core", "bench-rotation")], check=True,
                         capture_output=True, text=True).stdout
    # "slerp 25.8 19.0 ..." or "slerp (random pairs) 25.8 19.0 ...": the first slerp line.
    m = re.search(r"^slerp(?: \([a-z ]+\))?\s+([\d.]+)(?:\s+([\d.]+))?", rot, re.M)
    gl = json.loads(subprocess.run(["node", os.path.join(NODE, "glmatrix-slerp.mjs")], check=True,
                                   capture_output=True, text=True).stdout)
    ours_ns = float(m.group(1))
    peers = {"gl-matrix": gl["slerp_ns"]}
    if m.group(2):
        peers["graphene"] = float(m.group(2))
    row("1. slerp, one call", "ns", ours_ns, peers, f"{gl['slerp_ns'] / ours_ns:.1f}x", "", None,
        f"bench-rotation; gl-matrix ({gl['array_type']}) error {gl['max_error_rad']:.2g} rad")


# ---- figure 2: BVH -> glTF ---------------------------------------------------------------

def blender_env(blender):
    """Blender's embedded Python takes its home from the first python3 on PATH: a pyenv or
    venv python3 there (as when this script runs under one) hides the system's numpy, which
    the glTF exporter imports; the export then fails and Blender still exits 0. Blender's own
    folder first finds the python3 it was built against."""
    return dict(os.environ, PATH=os.path.dirname(os.path.realpath(blender)) + os.pathsep
                + os.environ.get("PATH", ""))


def written(path, peer):
    """Only a conversion that wrote its file counts (a peer may fail and exit 0)."""
    if not os.path.exists(path) or os.path.getsize(path) == 0:
        raise RuntimeError(f"{peer} wrote no {os.path.basename(path)}")


def figure2(files, blender):
    note("figure 2: BVH -> glTF whole-process conversion")
    strtof = os.path.join(BUILD, "tests", "bench", "bench-strtof")
    results = {}
    for path in files:
        name = os.path.basename(path)
        glb = os.path.join(WORK, "out-" + name.replace(".bvh", ""))
        for peer in ("broome", "three", "blender"):
            if os.path.exists(f"{glb}-{peer}.glb"):
                os.unlink(f"{glb}-{peer}.glb")
        r = {"strtof": median_runs([strtof, path], 5),
             "broome": median_runs([BROOME, f"--export-filename={glb}-broome.glb", path], 5),
             "three.js": median_runs(["node", os.path.join(NODE, "three-convert.mjs"), path,
                                      glb + "-three.glb"], 3)}
        written(f"{glb}-broome.glb", "broome")
        written(f"{glb}-three.glb", "three.js")
        if blender:
            try:
                r["Blender"] = run_timed([blender, "-b", "--factory-startup", "--python",
                                          os.path.join(BENCH, "blender-convert.py"), "--", path,
                                          glb + "-blender.glb"], env=blender_env(blender),
                                         timeout=3600)
                written(f"{glb}-blender.glb", "Blender")
            except (RuntimeError, OSError) as e:
                r.pop("Blender", None)
                note(f"Blender failed: {e}")
        results[name] = r
        b = r["broome"]["cpu"]
        peers = {k: v["cpu"] for k, v in r.items() if k != "broome"}
        ratio = ", ".join(f"{k} {v / b:.1f}x" for k, v in peers.items() if k != "strtof")
        ok = b <= 2 * r["strtof"]["cpu"]
        ok = ok and peers["three.js"] >= 10 * b
        # A goal against Blender is not met by Blender failing, nor judged without it.
        if blender:
            ok = ok and "Blender" in peers and peers["Blender"] >= 100 * b
        elif ok:
            ok = None
        row(f"2. BVH -> GLB {name}", "s CPU", b, peers,
            f"broome {b / r['strtof']['cpu']:.2f}x strtof's time; {ratio} broome's",
            "<= 2x strtof, >= 100x Blender, >= 10x three.js", ok,
            f"wall: broome {r['broome']['wall']:.2f} s, strtof {r['strtof']['wall']:.2f} s; "
            f"peak RSS: broome {r['broome']['rss_kib'] / 1024:.0f} MiB, strtof "
            f"{r['strtof']['rss_kib'] / 1024:.0f} MiB")
    return results


# ---- figure 3: key reduction -------------------------------------------------------------

def figure3():
    note("figure 3: key reduction vs uniform decimation")
    out = os.path.join(WORK, "reduce.json")
    env = dict(os.environ, BROOME_SHARED_DATA=os.path.join(SRC, "..", "shared", "data"))
    subprocess.run([os.path.join(BUILD, "tests", "bench", "bench-reduce"), f"--json={out}"],
                   check=True, env=env, stdout=subprocess.DEVNULL)
    for r in json.load(open(out)):
        bound = f"{r['angle_deg']} deg" + (f" / {r['distance'] * 10:g} mm" if r["distance"] > 0
                                           else "")
        row(f"3. reduce {r['file']} {bound}", "keys kept", r["reduce_keys"],
            {"uniform decimation": r["decimate_keys"]},
            f"{r['decimate_keys'] / r['reduce_keys']:.1f}x fewer keys", "", None,
            f"of {r['keys']}; {r['reduce_ms']:.0f} ms CPU; errors {r['reduce_err_deg']:.3f} deg "
            f"{r['reduce_err_distance'] * 10:.2f} mm; decimation step {r['decimate_step']}")


# ---- figures 4 and 5: the editor ---------------------------------------------------------

class Editor:
    """Xvfb, a settings keyfile and broome runs with the timing log (broome-frame-log.h)."""

    def __init__(self):
        self.tmp = tempfile.mkdtemp(prefix="broome-bench-")
        r, w = os.pipe()
        self.xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "1920x1200x24",
                                      "-nolisten", "tcp", "-noreset"], pass_fds=(w,),
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(w)
        data = b""
        while not data.endswith(b"\n"):
            chunk = os.read(r, 64)
            if not chunk:
                break
            data += chunk
        os.close(r)
        self.display = ":" + data.decode().strip()
        # The number comes before the server answers; wait until it does.
        for _ in range(100):
            if subprocess.run(["xdpyinfo"], env=dict(os.environ, DISPLAY=self.display),
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0:
                break
            time.sleep(0.1)
        # The pointer off the window: in the middle of the screen it would hover a view (and
        # show its tooltip) during playback.
        subprocess.run(["xdotool", "mousemove", "1919", "1199"],
                       env=dict(os.environ, DISPLAY=self.display), check=False)
        self.conf = os.path.join(self.tmp, "config", "glib-2.0", "settings")
        os.makedirs(self.conf)
        # A first guess at the window size for four 640x480 viewports (the side bar and the
        # timeline take about 442 x 84 pixels); fit() corrects it for the file shown.
        self.size = (1722, 1044)
        # The onion skin: 16 ghosts, 8 keys each side (the in-between ghosts off).
        self.inbetweens = False
        self.whole_skeleton = True
        self.write_settings()
        # Cache and data of its own: autosaves of other runs would open the recovery dialog
        # over the views (and take the scrub's clicks).
        self.env = dict(os.environ, DISPLAY=self.display, GDK_BACKEND="x11",
                        LIBGL_ALWAYS_SOFTWARE="1", NO_AT_BRIDGE="1", GSETTINGS_BACKEND="keyfile",
                        XDG_CONFIG_HOME=os.path.join(self.tmp, "config"),
                        XDG_CACHE_HOME=os.path.join(self.tmp, "cache"),
                        XDG_DATA_HOME=os.path.join(self.tmp, "data"),
                        GSETTINGS_SCHEMA_DIR=os.path.join(BUILD, "data"))

    def write_settings(self):
        with open(os.path.join(self.conf, "keyfile"), "w") as f:
            f.write("[io/github/broome/Broome]\nonion-before=8\nonion-after=8\n"
                    f"onion-whole-skeleton={'true' if self.whole_skeleton else 'false'}\n"
                    f"window-width={self.size[0]}\n"
                    f"window-height={self.size[1]}\nplayback-rate=60.0\n"
                    f"onion-inbetweens={'true' if self.inbetweens else 'false'}\n")

    def view_sizes(self, args):
        """{view: (width, height)} of the four viewports' first renders with args."""
        proc, log, _ = self.start(args, BROOME_BENCH_SELECT="5")
        try:
            _, ev = self.wait_for(log, lambda ev: True if len(
                {a[0] for _, k, a in ev if k == "render"}) >= 4 else None)
        finally:
            self.stop(proc)
        return {int(a[0]): (int(a[3]), int(a[4])) for _, k, a in ev if k == "render"}

    def fit(self, args, width=1280, height=960):
        """Sizes the window so that the 2x2 views together are width x height with args (the
        side bar widens with deeper bone trees). Returns the view sizes reached."""
        for _ in range(4):
            v = self.view_sizes(args)
            # 0 top (upper left), 1 perspective (upper right), 2 front (lower left)
            dw, dh = width - (v[0][0] + v[1][0]), height - (v[0][1] + v[2][1])
            if dw == 0 and dh == 0:
                break
            self.size = (self.size[0] + dw, self.size[1] + dh)
            self.write_settings()
        return v

    def start(self, args, **extra):
        log = os.path.join(self.tmp, f"frames-{time.monotonic_ns()}.log")
        env = dict(self.env, BROOME_FRAME_LOG=log, **extra)
        t0 = time.monotonic()
        proc = subprocess.Popen([BROOME] + args, env=env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        return proc, log, t0

    @staticmethod
    def events(log):
        out = []
        if os.path.exists(log):
            for line in open(log):
                p = line.split()
                if len(p) >= 2:
                    out.append((int(p[0]) / 1e6, p[1], p[2:]))
        return out

    def wait_for(self, log, pred, timeout=60):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            ev = self.events(log)
            hit = pred(ev)
            if hit is not None:
                return hit, ev
            time.sleep(0.01)
        raise RuntimeError("the editor did not get there in time")

    @staticmethod
    def stop(proc):
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()

    def close(self):
        self.xvfb.terminate()
        self.xvfb.wait()
        shutil.rmtree(self.tmp, ignore_errors=True)


def first_paint_after_render(ev):
    rendered = False
    for t, kind, _ in ev:
        if kind == "render":
            rendered = True
        elif kind == "paint" and rendered:
            return t
    return None


def cpu_ticks(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def playback(ed, bvh, seconds=10.0, warmup=3.0):
    ed.fit([bvh])
    proc, log, _ = ed.start([bvh], BROOME_BENCH_PLAY="1", BROOME_BENCH_SELECT="5")
    try:
        ed.wait_for(log, first_paint_after_render)
        time.sleep(warmup)
        c0, w0 = cpu_ticks(proc.pid), time.monotonic()
        start = time.monotonic()
        time.sleep(seconds)
        c1, w1 = cpu_ticks(proc.pid), time.monotonic()
    finally:
        ed.stop(proc)
    frames, current, cpu_frames, cpu, sizes = [], [], [], [], set()
    t_start = start
    for t, kind, a in ed.events(log):
        if t < t_start:
            continue
        if kind == "render":
            current.append(int(a[2]) / 1e3)
            # the process CPU time during the handler (llvmpipe's threads included)
            if len(a) > 5:
                cpu.append(int(a[5]) / 1e3)
            sizes.add(f"{a[3]}x{a[4]}")
        elif kind == "paint" and current:
            frames.append(sum(current))
            if cpu:
                cpu_frames.append(sum(cpu))
            current, cpu = [], []
    return {"frames": len(frames), "fps": len(frames) / seconds,
            "median_ms": statistics.median(frames) if frames else None,
            "p95_ms": sorted(frames)[int(0.95 * (len(frames) - 1))] if frames else None,
            "cpu_median_ms": statistics.median(cpu_frames) if cpu_frames else None,
            "cpu_p95_ms": (sorted(cpu_frames)[int(0.95 * (len(cpu_frames) - 1))]
                           if cpu_frames else None),
            "cpu_percent": 100 * (c1 - c0) / (w1 - w0), "viewports": sorted(sizes)}


def scrub(ed, bvh, clicks=15):
    """Per click on the timeline's ruler: ms from the scrub event to the paint after all four
    views rendered the new time (the pose; after a jump the ghosts wait until the time rests,
    see broome_view_state_get_ghosts_wait), and to the paint after they rendered it with the
    ghosts (the render line's last field)."""
    ed.fit([bvh])
    proc, log, _ = ed.start([bvh], BROOME_BENCH_SELECT="5")
    lat, full = [], []
    try:
        (_, ev) = ed.wait_for(log, lambda ev: first_paint_after_render(ev) and (
            [a for _, k, a in ev if k == "timeline"] or None), timeout=30)
        x, y, w, h = map(int, [a for _, k, a in ev if k == "timeline"][-1])
        # A person's first click comes after the window appeared, not within a millisecond of
        # it: start-up's idle work (the warm-up of the paths a click takes) is let finish.
        time.sleep(0.5)
        for i in range(clicks):
            # On the ruler (the top 24 pixels right of the 118-pixel bone names, see
            # broome-timeline.h): a click on a row below would pick a key instead of scrubbing.
            px = x + 140 + (w - 160) * ((i * 7) % clicks) / (clicks - 1)
            n0 = len(ed.events(log))
            subprocess.run(["xdotool", "mousemove", str(int(px)), str(y + 12), "click", "1"],
                           env=ed.env, check=True)

            def presented(ev):
                tail = ev[n0:]
                scrubs = [(t, a[0]) for t, k, a in tail if k == "scrub"]
                if not scrubs:
                    return None
                t_s, when = scrubs[0]
                views, ghosted, pose = set(), set(), None
                for t, k, a in tail:
                    if t < t_s:
                        continue
                    if k == "render" and a[1] == when:
                        views.add(a[0])
                        if len(a) < 7 or a[6] == "1":
                            ghosted.add(a[0])
                    elif k == "paint" and len(views) >= 4:
                        pose = t - t_s if pose is None else pose
                        if len(ghosted) >= 4:
                            return pose, t - t_s
                return None

            (latency, complete), _ = ed.wait_for(log, presented, timeout=30)
            lat.append(latency * 1e3)
            full.append(complete * 1e3)
            time.sleep(0.2)
    finally:
        ed.stop(proc)
    return {"median_ms": statistics.median(lat), "max_ms": max(lat), "clicks": len(lat),
            "ghosts_median_ms": statistics.median(full), "ghosts_max_ms": max(full)}


def startup(ed, runs=5):
    """Median ms from the process start to the first paint after a render, and a detail text
    with the median time each start-up stage was reached (the editor's "stage" lines)."""
    ed.fit([])
    times = []
    stages = {}
    for _ in range(runs):
        proc, log, t0 = ed.start([])
        try:
            t, ev = ed.wait_for(log, first_paint_after_render)
            times.append((t - t0) * 1e3)
            seen = {}
            for when, kind, args in ev:
                name = args[0] if kind == "stage" and args else (
                    "first render" if kind == "render" else None)
                if name is not None and name not in seen and when <= t:
                    seen[name] = (when - t0) * 1e3
            for name, ms in seen.items():
                stages.setdefault(name, []).append(ms)
        finally:
            ed.stop(proc)
    order = sorted(stages, key=lambda n: statistics.median(stages[n]))
    detail = (f"median of {runs} runs (process start to the first paint after a render); stages "
              "reached, median ms from the start: "
              + ", ".join(f"{n} {statistics.median(stages[n]):.0f}" for n in order))
    return statistics.median(times), detail


def guarded(figure, measure):
    """Runs one measurement; a failure becomes a row that says so instead of ending the run."""
    try:
        measure()
    except Exception as e:  # noqa: BLE001 - any failure of a peer or of the editor
        note(f"{figure}: not measured: {e}")
        row(figure, "-", None, {}, None, "", False, f"not measured: {str(e)[:200]}")


def scrub_row(ed):
    s = scrub(ed, gen("ui-100.bvh", 100, 600, 30, 500))
    row("4. scrub latency, 100 bones", "ms", s["median_ms"], {}, None, "<= 17 ms",
        s["max_ms"] <= 17, f"max {s['max_ms']:.1f} ms over {s['clicks']} clicks, the first "
        "0.5 s after the first frame (timeline event handled -> paint after all four views "
        "rendered the new pose; the 16 ghosts follow once the time has rested 60 ms: median "
        f"{s['ghosts_median_ms']:.1f}, max {s['ghosts_max_ms']:.1f} ms)")


def renderer_row(bones, seek=False, ghosts=True):
    """bench-draw: the four views' draws on an offscreen context, without the toolkit; with
    seek, a jump about the clip at every frame (as clicks on the timeline) instead of playback;
    without ghosts, the pose and trail alone."""
    bvh = gen(f"ui-{bones}.bvh", bones, 600, 30, 400 + bones)
    out = subprocess.run([os.path.join(BUILD, "tests", "bench", "bench-draw"), "--frames=240",
                          bvh] + (["--seek"] if seek else []) + ([] if ghosts else ["--ghosts=0"]),
                         capture_output=True, text=True, check=True).stdout
    cpu = re.search(r"four draws \(process CPU\)\s+median\s+([\d.]+) ms\s+p95\s+([\d.]+) ms", out)
    wall = re.search(r"four draws \(wall\)\s+median\s+([\d.]+) ms\s+p95\s+([\d.]+) ms", out)
    build = re.search(r"scene build \(CPU\)\s+median\s+([\d.]+) ms", out)
    label = (", seeks" if seek else "") + ("" if ghosts else ", no ghosts")
    row(f"4. renderer alone, {bones} bones{label}, four draws p95",
        "ms/frame CPU", float(cpu.group(2)), {}, None, "", None,
        f"bench-draw on an offscreen context (no toolkit): process CPU median {cpu.group(1)} ms; "
        f"wall median {wall.group(1)} p95 {wall.group(2)} ms; scene build median "
        f"{build.group(1)} ms; four 640x480 views, "
        + ("16 ghosts, whole skeleton" if ghosts else "no ghosts") + ", + trail"
        + ("; a jump of 7.37 s at every frame (as clicks on the timeline)" if seek
           else "; 60 Hz playback"))


def figure4_5(large_bvh):
    ed = Editor()
    try:
        if "4" in ONLY:
            note("figure 4: editor drawing under Xvfb/llvmpipe")
            # The goal rows: 16 ghosts of the whole skeleton. Then the in-between ghosts added,
            # and the editor's default scope (the selected bone's chain), for reference.
            for bones, goal, inbetweens, whole in ((100, 10.0, False, True),
                                                   (300, 14.0, False, True),
                                                   (100, None, True, True),
                                                   (100, None, False, False)):
                bvh = gen(f"ui-{bones}.bvh", bones, 600, 30, 400 + bones)
                ed.inbetweens, ed.whole_skeleton = inbetweens, whole
                ed.write_settings()
                r = playback(ed, bvh)
                ghosts = ("16 key ghosts (8 each side) and their in-between ghosts at 60 Hz"
                          if inbetweens else "16 ghosts (8 keys each side)")
                scope = "whole skeleton" if whole else "the selected bone's chain (the default)"
                label = (", + in-between ghosts" if inbetweens else
                         ", ghosts of the chain" if not whole else "")
                row(f"4. playback {bones} bones{label}, "
                    "render handlers p95", "ms/frame", r["p95_ms"], {},
                    None, f"<= {goal} ms" if goal else "",
                    (r["p95_ms"] is not None and r["p95_ms"] <= goal) if goal else None,
                    f"median {fmt(r['median_ms'])} ms, {r['frames']} frames at "
                    f"{r['fps']:.1f} fps, CPU {r['cpu_percent']:.0f}% of a core; CPU time in "
                    f"the handlers median {fmt(r['cpu_median_ms'])} ms p95 "
                    f"{fmt(r['cpu_p95_ms'])} ms; "
                    f"viewports {' '.join(r['viewports'])}, {ghosts}, {scope}, + trail; a "
                    "view's time is its drawing and the read-back into the picture GTK paints")
            ed.inbetweens, ed.whole_skeleton = False, True
            ed.write_settings()
            for bones in (100, 300):
                guarded(f"4. renderer alone, {bones} bones",
                        lambda bones=bones: renderer_row(bones))
            guarded("4. renderer alone, 100 bones, seeks", lambda: renderer_row(100, True))
            guarded("4. renderer alone, 100 bones, no ghosts",
                    lambda: renderer_row(100, ghosts=False))
            guarded("4. scrub latency, 100 bones", lambda: scrub_row(ed))
        if "5" in ONLY:
            note("figure 5: start-up and memory")
            st, st_detail = startup(ed)
            row("5. start-up to first frame (demo)", "ms", st, {}, None, "<= 400 ms", st <= 400,
                st_detail)
            pp = median_runs([BROOME, "--print-pose=0"], 10, env=ed.env)
            row("5. broome --print-pose=0 (demo)", "ms", pp["wall"] * 1e3, {}, None, "<= 20 ms",
                pp["wall"] * 1e3 <= 20, f"CPU {pp['cpu'] * 1e3:.1f} ms")
    finally:
        ed.close()
    if "5" in ONLY and large_bvh:
        out = subprocess.run(["/usr/bin/time", "-v", BROOME,
                              f"--export-filename={os.path.join(WORK, 'peak.glb')}", large_bvh],
                             capture_output=True, text=True, check=True).stderr
        kib = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", out).group(1))
        size = os.path.getsize(large_bvh) / 2**20
        glb = os.path.getsize(os.path.join(WORK, "peak.glb")) / 2**20
        row(f"5. peak memory, converting {os.path.basename(large_bvh)}", "MiB", kib / 1024, {},
            None, "", None, f"/usr/bin/time -v; input {size:.0f} MiB (mapped, pages given back "
            f"once read), output {glb:.0f} MiB (its float32 buffer is built in memory)")


def machine():
    model = subprocess.run("lscpu | grep 'Model name'", shell=True, capture_output=True,
                           text=True).stdout.split(":", 1)[-1].strip()
    mem = int(open("/proc/meminfo").read().split()[1]) / 2**20
    return {"cpu": model, "cores": os.cpu_count(), "ram_gib": round(mem, 1),
            "load_average": os.getloadavg()}


def write_table(info):
    peer_names = []
    for r in ROWS:
        for k in r["peers"]:
            if k not in peer_names:
                peer_names.append(k)
    head = ["figure", "unit", "Broome"] + peer_names + ["ratio", "goal", "met?"]
    lines = [head]
    for r in ROWS:
        met = "-" if r["met"] is None else ("yes" if r["met"] else "NO")
        lines.append([r["figure"], r["unit"], fmt(r["broome"])]
                     + [fmt(r["peers"].get(k)) for k in peer_names]
                     + [r["ratio"] or "-", r["goal"] or "-", met])
    widths = [max(len(str(l[i])) for l in lines) for i in range(len(head))]
    for l in lines:
        print("  ".join(str(c).ljust(w) for c, w in zip(l, widths)))
    for r in ROWS:
        if r["detail"]:
            print(f"  {r['figure']}: {r['detail']}")
    md = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    md += ["| " + " | ".join(str(c) for c in l) + " |" for l in lines[1:]]
    md.append("")
    md += [f"- {r['figure']}: {r['detail']}" for r in ROWS if r["detail"]]
    md.append("")
    md.append(f"Machine: {info['cpu']}, {info['cores']} cores, {info['ram_gib']} GiB RAM; load "
              f"average at the start {info['load_average'][0]:.1f}.")
    with open(os.path.join(BUILD, "bench.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(BUILD, "bench.json"), "w") as f:
        json.dump({"machine": info, "rows": ROWS}, f, indent=1)
    note(f"wrote {os.path.join(BUILD, 'bench.json')} and bench.md")


def main():
    os.makedirs(WORK, exist_ok=True)
    if "--merge" in OPTS and os.path.exists(os.path.join(BUILD, "bench.json")):
        # Keeps the rows of the figures not run this time.
        for r in json.load(open(os.path.join(BUILD, "bench.json")))["rows"]:
            if r["figure"].split(".")[0] not in ONLY:
                ROWS.append(r)
    info = machine()
    blender = None if "--no-blender" in OPTS else shutil.which("blender")
    files = [gen("mocap-100x1800.bvh", 100, 1800, 30, 100),
             gen("mocap-31x36000.bvh", 31, 36000, 120, 31)]
    if "1" in ONLY:
        guarded("1. pose sampling", figure1)
    if "2" in ONLY:
        guarded("2. BVH -> glTF", lambda: figure2(files, blender))
    if "3" in ONLY:
        guarded("3. key reduction", figure3)
    if "4" in ONLY or "5" in ONLY:
        guarded("4./5. editor", lambda: figure4_5(files[1]))
    ROWS.sort(key=lambda r: r["figure"].split(".")[0])
    write_table(info)


if __name__ == "__main__":
    main()
