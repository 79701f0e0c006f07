#!/usr/bin/env python3
"""The contact loops of src/dem/contact_lanes.cpp compile to SIMD code, every one of them.

    contact_lanes_vectorised.py BUILD_DIR

Compiles contact_lanes.cpp once more with the build's own command (compile_commands.json) and
GCC's -fopt-info-vec-missed, and fails if GCC reports a loop it could not vectorise at the
kernel's loop (the `for` under `#pragma GCC ivdep`). A loop left scalar still gives the right
bits, so no other test notices; it made the force pass 1.8x slower once (a select on a flag of
the material inside the loop).
"""

import json
import pathlib
import shlex
import subprocess
import sys
import tempfile

build = pathlib.Path(sys.argv[1])
source = pathlib.Path(__file__).resolve().parents[2] / "src" / "dem" / "contact_lanes.cpp"
lines = source.read_text().splitlines()
pragma = next(k for k, l in enumerate(lines) if "#pragma GCC ivdep" in l)
loop_line = pragma + 2  # 1-based line of the `for` that follows the pragma
entry = next(e for e in json.loads((build / "compile_commands.json").read_text())
             if e["file"].endswith("dem/contact_lanes.cpp"))
args = shlex.split(entry["command"])
with tempfile.TemporaryDirectory() as tmp:
    args[args.index("-o") + 1] = str(pathlib.Path(tmp) / "lanes.o")
    out = subprocess.run(args + ["-fopt-info-vec-missed", "-fopt-info-vec-optimized"],
                         cwd=entry["directory"], capture_output=True, text=True)
if out.returncode != 0:
    sys.exit(out.stderr)
report = (out.stdout + out.stderr).splitlines()
at_loop = [l for l in report if f"contact_lanes.cpp:{loop_line}:" in l]
missed = [l for l in at_loop if "couldn't vectorize loop" in l]
done = [l for l in at_loop if "loop vectorized" in l]
print(f"contact_lanes.cpp:{loop_line}: {len(done)} vectorised loop bodies, "
      f"{len(missed)} left scalar")
if missed or not done:
    sys.exit("the contact loop is not vectorised in every variant; see -fopt-info-vec-missed")
