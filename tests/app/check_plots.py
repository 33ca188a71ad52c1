"""Runs scripts/plot_run.py on a results folder (per-run pictures and a one-run series chart) and
checks that every picture is a PNG of a sensible size and that no temporary file is left; then
that --stand-in accepts the run's own scene relabelled and refuses one with other physics.

    python3 check_plots.py <scripts/plot_run.py> <results folder>
"""
import os
import subprocess
import sys
import tempfile


def main():
    script, folder = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        chart = os.path.join(tmp, "series.png")
        out = subprocess.run([sys.executable, script, folder, "--chart", chart],
                             capture_output=True, text=True)
        if out.returncode != 0:
            print(out.stdout, out.stderr)
            print("FAIL: plot_run.py exited with", out.returncode)
            return 1
        paths = [os.path.join(folder, n) for n in
                 ("crack_pattern.png", "max_principal_stress.png", "pressure_history.png")]
        paths.append(chart)
        for p in paths:
            with open(p, "rb") as f:
                head = f.read(8)
            size = os.path.getsize(p)
            if head != b"\x89PNG\r\n\x1a\n" or size < 10000:
                print(f"FAIL: {p} is not a PNG picture ({size} bytes)")
                return 1
        left = [n for n in os.listdir(folder) if ".tmp" in n]
        if left:
            print("FAIL: temporary files left:", left)
            return 1
        # A folder without summary.json is refused with a clear message.
        bad = subprocess.run([sys.executable, script, tmp], capture_output=True, text=True)
        if bad.returncode == 0 or "no summary.json" not in bad.stderr:
            print("FAIL: plot_run.py accepted a folder without summary.json:", bad.stderr)
            return 1
        # --stand-in: the run's scene with other [scene] labels is accepted, one with another
        # loading rate is refused, naming the table that differs.
        with open(os.path.join(folder, "scene.toml")) as f:
            text = f.read()
        relabelled = os.path.join(tmp, "relabelled.toml")
        with open(relabelled, "w") as f:
            f.write(text.replace('name = "quick"', 'name = "relabelled"', 1))
        other = os.path.join(tmp, "other.toml")
        with open(other, "w") as f:
            f.write(text.replace("rate = 20.0e3", "rate = 40.0e3", 1))
        if text.count('name = "quick"') != 1 or text.count("rate = 20.0e3") != 1:
            print("FAIL: the quick scene no longer has the lines this check edits")
            return 1
        chart2 = os.path.join(tmp, "stand_in.png")
        ok = subprocess.run([sys.executable, script, "--chart-only", "--chart", chart2, folder,
                             "--stand-in", folder, relabelled], capture_output=True, text=True)
        if ok.returncode != 0 or os.path.getsize(chart2) < 10000:
            print("FAIL: --stand-in refused the relabelled scene:", ok.stderr)
            return 1
        refused = subprocess.run([sys.executable, script, "--chart-only", "--chart", chart2,
                                  folder, "--stand-in", folder, other],
                                 capture_output=True, text=True)
        if refused.returncode == 0 or "tables loading differ" not in refused.stderr:
            print("FAIL: --stand-in accepted a scene with another rate:", refused.stderr)
            return 1
    print("OK:", ", ".join(os.path.basename(p) for p in paths), "and --stand-in")
    return 0


if __name__ == "__main__":
    sys.exit(main())
