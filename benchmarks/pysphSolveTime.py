#!/usr/bin/env python3
"""Time the solve of a PySPH example application, without its set-up.

Usage: pysphSolveTime.py EXAMPLE.py CLASS [PySPH options ...]

Run by ./Allbench -peers with the Python of the user's PySPH installation.
The set-up (particles, code generation and compilation, which PySPH caches in
~/.pysph) is timed apart from the solve.  Prints one line at the end:
    pysph: particles N steps S solveSeconds T setupSeconds U threads P
"""
import importlib.util
import sys
import time


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    example, name, options = sys.argv[1], sys.argv[2], sys.argv[3:]
    spec = importlib.util.spec_from_file_location("peerExample", example)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    app = getattr(module, name)()
    start = time.perf_counter()
    app.setup(options)
    setUp = time.perf_counter()
    app.solve()
    end = time.perf_counter()
    particles = sum(pa.get_number_of_particles() for pa in app.solver.particles)
    threads = 1
    try:
        from compyle.config import get_config
        if get_config().use_openmp:
            from pysph.base.omp_threads import get_number_of_threads
            threads = get_number_of_threads()
    except ImportError:
        threads = -1
    print("pysph: particles %d steps %d solveSeconds %.6g setupSeconds %.6g threads %d"
          % (particles, app.solver.count, end - setUp, setUp - start, threads), flush=True)


if __name__ == "__main__":
    main()
