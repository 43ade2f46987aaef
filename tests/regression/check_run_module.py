"""tools/sphlua_run against the executable: --list-params gives every
parameter of a deck with its type and default exactly as sph.params declares
them (and runs nothing: no output directory appears), a run's summary.json
carries its own CPU seconds and peak memory, and a failed run is reported
with its exit code and the summary it left."""
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import sphlua_run  # noqa: E402


def main(exe):
    with tempfile.TemporaryDirectory() as work:
        deck = os.path.join(work, "params.lua")
        with open(deck, "w") as f:
            f.write('local p = sph.params{ n = 12, dx = 0.5, name = "bar", stiff = false }\n'
                    'error("never reached: --list-params stops at sph.params")\n')
        params = sphlua_run.deck_params(exe, deck)
        want = {"n": ("integer", 12), "dx": ("number", 0.5), "name": ("string", "bar"), "stiff": ("boolean", False)}
        got = {k: (v["type"], v["default"]) for k, v in params.items()}
        assert got == want, got
        assert not os.path.exists(os.path.join(ROOT, "out", "params")), "--list-params wrote output"
        r = subprocess.run([exe, deck, "--list-params", "n=3"], capture_output=True, text=True)
        assert r.returncode == 2 and "give no name=value" in r.stderr, r.stderr

        out = os.path.join(work, "rods")
        s = sphlua_run.run_deck(exe, "decks/rods.lua", {"n": 40}, out=out, extra=["--steps", "50"])
        assert s["status"] == "ok" and s["deck"] == "decks/rods.lua", s
        assert 0 < s["cpu_s"] < 60 and 1 < s["max_rss_mb"] < 4096, (s["cpu_s"], s["max_rss_mb"])
        t, ke = sphlua_run.read_series(sphlua_run.series_file(out), "ke")
        assert len(t) == len(ke) > 0

        bad = os.path.join(work, "bad.lua")
        with open(bad, "w") as f:
            f.write("local p = sph.params{ n = 1 }\nerror('deck fails')\n")
        try:
            sphlua_run.run_deck(exe, bad, out=os.path.join(work, "bad"))
            raise AssertionError("a failing deck passed")
        except sphlua_run.RunFailed as e:
            assert e.returncode == 1 and "deck fails" in e.output, e.output
    print("sphlua_run: parameters, cpu_s, max_rss_mb and failures as expected")


if __name__ == "__main__":
    main(os.path.abspath(sys.argv[1]))
