"""What the case-checking scripts share: their command line (CSPH_EXE CASE OUTDIR TOLERANCE [extra csph
options]), a case file's options with the extra ones on top, and csph run under mpiexec (as root too)."""
import os
import subprocess
import sys

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")


def command_line(doc):
    """exe, case, outdir, tolerance, extra options; the usage (doc) and exit 1 if too few"""
    if len(sys.argv) < 5:
        sys.exit(doc)
    return sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), sys.argv[5:]


def case_options(case, extra=()):
    """option -> first value of the case file, overridden by extra (pairs)"""
    o = {l.split()[0]: (l.split() + [""])[1] for l in open(case) if l.startswith("-")}
    for k, v in zip(extra[::2], extra[1::2]):
        o[k] = v
    return o


def run(exe, case, out, args=(), ranks=2):
    return subprocess.run(["mpiexec", "-n", str(ranks), exe, "-options_file", case, "-csph_output", out] + list(args),
                          env=ENV, capture_output=True, text=True)
