"""What the Python test drivers share (tests/web, tests/interop): a check that prints its line
and remembers a failure, and a command that must succeed."""
import subprocess

failures = []


def check(ok, what):
    """Prints "ok" or "FAIL" and what was checked; a failure is kept for the exit status."""
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def run(*args):
    """The command's stdout; raises RuntimeError with the end of its stderr where it fails."""
    r = subprocess.run(list(args), capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError("%s: %s" % (" ".join(args), r.stderr.strip()[-500:]))
    return r.stdout


def status():
    """The exit status of a driver: 1 after any failed check, else 0."""
    return 1 if failures else 0
