"""Takes the user's guide's screenshots from the real ParaView client, and checks them.

Each shot is a recorded QtTesting script (Testing/Documentation/Shots/<name>.xml) played in
`paraview` with the SonicVolume plugin on an X server of its own (Xvfb -displayfd), the window
1280x1024 as when maximised on that screen. The script's <pqcheck> events assert what the
picture must show (a match count, an alarm, the page of the help); when the client reports the
script finished with success, the screen is captured with ffmpeg's x11grab and written as
OUTDIR/<name>.png (OUTDIR is the build folder for the test; --update writes into
Plugin/Documentation/images, where the guide takes them from).

Checks per shot, in this order:
1. the script ran to the end and every <pqcheck> held ("Success = true" in the client's log);
2. the picture is not blank (the standard deviation of its grey levels is above 10: a black
   or empty screen reads 0-2, a ParaView window about 40-60);
3. against the guide's copy (Plugin/Documentation/images/<name>.png): with the same ParaView
   version as the one that took the guide's pictures (images/screenshots.json), at most 2 % of
   the pixels may differ by more than 48 grey levels (a text cursor, a blinking caret or
   antialiasing of another font build move far fewer; a different picture, e.g. a query
   without matches or another camera, moves 5-40 %); with another ParaView version (which
   draws its widgets differently) this pixel comparison is skipped and said so, and 1.-2.
   are what holds: the content, asserted by the script, is the same on both versions.
Usage: python3 guide_screenshots.py SOURCE_DIR PLUGIN_DIR OUTDIR [--update] [--only NAME...]
       [--help-row N]   (the row of SonicVolume in the help's contents, from CMake)
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

SHOTS = [
    # name, the client's extra arguments ({source}: the source tree, {data}: the data folder)
    ("t1-hear-a-field", []),
    ("t2-find-a-pattern", []),
    ("t3-symmetry-break", ["--state={source}/Data/vortex_demo.pvsm"]),
    ("t4-change-over-time", []),
    ("t5-scripting-at-scale", ["--state={data}/t5_batch_result.pvsm"]),
    ("help-in-paraview", []),
]
SCREEN = (1280, 1024)
MAX_CHANGED_FRACTION = 0.02
CHANGED_LEVEL = 48
MIN_GREY_STD = 10.0


def paraview_version():
    out = subprocess.run(["pvpython", "--version"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True).stdout
    for word in out.split():
        if word[:1].isdigit():
            return word
    return "unknown"


def read_png_grey(path):
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-f", "rawvideo", "-pix_fmt", "gray",
                          "-"], check=True, stdout=subprocess.PIPE).stdout
    size = subprocess.run(["ffprobe", "-v", "error", "-show_entries", "stream=width,height", "-of",
                           "csv=p=0", path], check=True, stdout=subprocess.PIPE,
                          universal_newlines=True).stdout.strip().split(",")
    width, height = int(size[0]), int(size[1])
    return np.frombuffer(raw, np.uint8).reshape(height, width).astype(float)


def start_xvfb(tmp):
    fifo = os.path.join(tmp, "displayfd")
    os.mkfifo(fifo)
    read_end = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)
    write_end = os.open(fifo, os.O_WRONLY)
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0",
                             "%dx%dx24" % SCREEN, "-nolisten", "tcp", "-noreset"], pass_fds=(write_end,),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_end)
    display, deadline = b"", time.time() + 30
    while not display.endswith(b"\n") and time.time() < deadline:
        try:
            display += os.read(read_end, 16)
        except BlockingIOError:
            time.sleep(0.1)
    os.close(read_end)
    if not display.strip():
        xvfb.kill()
        raise RuntimeError("Xvfb reported no display")
    return xvfb, ":" + display.decode().strip()


def fresh_home(tmp, version):
    """ParaView settings of a fresh user: no welcome dialog, a 1280x1024 main window."""
    home = os.path.join(tmp, "home")
    config = os.path.join(home, "config", "ParaView")
    os.makedirs(config, exist_ok=True)
    with open(os.path.join(config, "ParaView%s.ini" % version), "w") as f:
        f.write("[General]\nGeneralSettings.ShowWelcomeDialog=0\n[MainWindow]\n"
                "Size=@Size(%d %d)\n" % SCREEN)
    with open(os.path.join(config, "ParaView-UserSettings.json"), "w") as f:
        f.write('{"settings":{"GeneralSettings":{"ShowWelcomeDialog":0}}}\n')
    return home


# What a client prints when its X server went away right after reporting its display: a server
# of another test that was shutting down can remove the new server's socket (same display
# number, just released). Nothing of the shot ran then, so it is taken again on a new server.
NO_DISPLAY = "could not connect to display"


def take(name, extra, args, version, tmp, attempts=3):
    for attempt in range(1, attempts + 1):
        try:
            return take_once(name, extra, args, version, tmp)
        except AssertionError as error:
            if NO_DISPLAY not in str(error) or attempt == attempts:
                raise
            print("%s: the X server was gone before the client started (attempt %d of %d): "
                  "taking it again on a new server" % (name, attempt, attempts))


def take_once(name, extra, args, version, tmp):
    source_script = os.path.join(args.source, "Testing", "Documentation", "Shots", name + ".xml")
    with open(source_script) as f:
        text = f.read().replace("@SONICVOLUME_HELP_ROW@", str(args.help_row))
    script = os.path.join(tmp, name + ".xml")
    with open(script, "w") as f:
        f.write(text)
    log_path = os.path.join(args.outdir, name + ".log")
    xvfb, display = start_xvfb(tmp)
    client = None
    try:
        home = fresh_home(tmp, version)
        env = dict(os.environ, HOME=home, XDG_CONFIG_HOME=os.path.join(home, "config"),
                   DISPLAY=display, PV_PLUGIN_PATH="")
        env.setdefault("ALSOFT_DRIVERS", "null")
        command = ["paraview", "--plugin-search-paths=" + args.plugin_dir, "--plugins=SonicVolume",
                   "--test-script=" + script, "--data-directory=" + args.data,
                   "--test-directory=" + args.outdir]
        command += [e.format(source=args.source, data=args.data) for e in extra]
        with open(log_path, "w") as log:
            client = subprocess.Popen(command, cwd=args.source, env=env, stdout=log,
                                      stderr=subprocess.STDOUT)
            deadline = time.time() + args.timeout
            missing_since = None
            while time.time() < deadline and client.poll() is None:
                with open(log_path, errors="replace") as f:
                    text = f.read()
                if "is finished" in text:
                    break
                if "Couldn't find object" in text and not missing_since:
                    missing_since = time.time()  # QtTesting may then wait forever
                if missing_since and time.time() - missing_since > 5:
                    break
                time.sleep(0.5)
        with open(log_path, errors="replace") as f:
            text = f.read()
        if "Success =  true" not in text and "Success = true" not in text:
            raise AssertionError("%s: the script did not finish with every check passing "
                                 "(log %s):\n%s" % (name, log_path, text[-3000:]))
        time.sleep(args.settle)  # let the last events paint
        png = os.path.join(args.outdir, name + ".png")
        subprocess.run(["ffmpeg", "-v", "error", "-y", "-f", "x11grab", "-draw_mouse", "0", "-video_size",
                        "%dx%d" % SCREEN, "-i", display, "-frames:v", "1", png], check=True)
        return png
    finally:
        if client is not None and client.poll() is None:
            client.kill()
            client.wait()
        xvfb.kill()
        xvfb.wait()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("source")
    parser.add_argument("plugin_dir")
    parser.add_argument("outdir")
    parser.add_argument("--data", help="folder of the shots' data (the fixtures' output)")
    parser.add_argument("--update", action="store_true", help="write into the guide's images")
    parser.add_argument("--only", nargs="*", default=None)
    parser.add_argument("--timeout", type=float, default=240.0)
    parser.add_argument("--settle", type=float, default=3.0)
    parser.add_argument("--help-row", type=int, default=1,
                        help="SonicVolume's row in the help contents (@SONICVOLUME_HELP_ROW@)")
    args = parser.parse_args()
    args.source = os.path.abspath(args.source)
    args.data = os.path.abspath(args.data or args.outdir)
    os.makedirs(args.outdir, exist_ok=True)
    images = os.path.join(args.source, "Plugin", "Documentation", "images")
    manifest_path = os.path.join(images, "screenshots.json")
    manifest = {}
    if os.path.exists(manifest_path):
        with open(manifest_path) as f:
            manifest = json.load(f)
    version = paraview_version()
    failures = []
    for name, extra in SHOTS:
        if args.only and name not in args.only:
            continue
        tmp = tempfile.mkdtemp(prefix="sonicvolume-shot-")
        try:
            png = take(name, extra, args, version, tmp)
            grey = read_png_grey(png)
            if grey.std() < MIN_GREY_STD:
                raise AssertionError("%s: the picture is blank (grey std %.1f)" % (name, grey.std()))
            guide = os.path.join(images, name + ".png")
            if args.update:
                shutil.copy(png, guide)
                manifest["paraview"] = version
                print("%s: written into the guide (%s)" % (name, guide))
            elif not os.path.exists(guide):
                raise AssertionError("%s: the guide has no %s (run with --update)" % (name, guide))
            elif manifest.get("paraview") != version:
                print("%s: shown as asserted; pixels not compared (the guide's pictures are "
                      "from ParaView %s, this is %s)" % (name, manifest.get("paraview"), version))
            else:
                reference = read_png_grey(guide)
                if reference.shape != grey.shape:
                    raise AssertionError("%s: %s against the guide's %s" % (name, grey.shape,
                                                                            reference.shape))
                changed = float((np.abs(reference - grey) > CHANGED_LEVEL).mean())
                print("%s: %.2f %% of the pixels differ from the guide's picture"
                      % (name, 100 * changed))
                if changed > MAX_CHANGED_FRACTION:
                    raise AssertionError("%s: %.1f %% of the pixels differ from the guide's (%s): "
                                         "the guide's picture has drifted from the product; look "
                                         "at %s and run with --update" % (name, 100 * changed,
                                                                           guide, png))
        except (AssertionError, RuntimeError, subprocess.CalledProcessError) as error:
            failures.append(str(error))
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    if args.update:
        with open(manifest_path, "w") as f:
            json.dump(manifest, f, indent=1)
            f.write("\n")
    if failures:
        for f in failures:
            print("FAIL:", f)
        sys.exit(1)
    print("guide screenshots: all taken and checked")


if __name__ == "__main__":
    main()
