#!/usr/bin/env python3
"""Share of CPU time per SIMPLE stage from a perf call-graph profile of bench_fluid_simple.

Usage (docs/performance/fluid.md):
  OMP_NUM_THREADS=1 perf record -F 250 --call-graph dwarf,16384 -o perf.data -- \
      build/fluidbench/bench/bench_fluid_simple --benchmark_filter=BM_Cavity2D/128/1/
  perf script --no-inline -i perf.data | python3 bench/fluid/perf_stages.py

Each sample is given to the first stage (in the order below) that has a frame on its stack, so
a linear solve called from the pressure corrector counts as a linear solve, not as pressure
assembly, and the MLS rows applied inside the momentum assembly count as reconstruction.
The one-off operator set-up (FluidSolver::ensure_operators, plus samples whose stack the
unwinder truncated inside frazil::mls / dense Eigen factorisations, which only the set-up
calls) is reported apart; the stage shares are of the outer-iteration time without it.
"""
import collections
import re
import sys

SETUP = "set-up (operators, once)"
OUTSIDE = "outside (mesh generation, solver construction, benchmark)"
STAGES = [
    (SETUP, re.compile(r"FluidSolver::ensure_operators")),
    ("pressure linear solve (CG+IC)", re.compile(r"EigenCgIc::solve")),
    ("momentum linear solve (BiCGSTAB+ILUT)", re.compile(r"EigenBicgstabIlut::solve")),
    ("gradient / MLS reconstruction",
     re.compile(r"LeastSquaresGradient::apply|MlsFaceIntegralGradient::apply|"
                r"MlsFaceReconstruction::(?!MlsFaceReconstruction)|boundary_face_gradient")),
    ("momentum assembly", re.compile(r"assemble_momentum")),
    ("Rhie-Chow + pressure assembly",
     re.compile(r"compute_hbya|predict_face_fluxes|MlsFluxCorrection::apply|correct_pressure")),
    ("momentum residual and copies (solve_momentum rest)", re.compile(r"solve_momentum")),
    ("rest of the outer iteration (corrections, boundary)",
     re.compile(r"FluidSolver::solve_steady")),
]
TRUNCATED_SETUP = re.compile(r"frazil::mls::|LLT<|gebp_kernel|triangular_solve_(vector|matrix)|"
                             r"gemm_pack|rcond_|ShapeFunction|__ieee754_exp")


def symbol(frame):
    parts = frame.split(None, 1)
    return re.sub(r"\+0x[0-9a-f]+.*", "", parts[1] if len(parts) > 1 else "").strip()


def classify(frames):
    for name, rx in STAGES:
        if any(rx.search(f) for f in frames):
            return name
    if any(TRUNCATED_SETUP.search(f) for f in frames):
        return SETUP
    return OUTSIDE


def main():
    counts = collections.Counter()
    setup_leaf = collections.Counter()
    frames = []

    def flush():
        if not frames:
            return
        stage = classify(frames)
        counts[stage] += 1
        if stage == SETUP:
            leaf = next((symbol(f) for f in frames if "frazil::" in f), "?")
            setup_leaf[leaf[:90]] += 1

    for line in sys.stdin:
        if not line.strip():
            flush()
            frames = []
        elif line[0] in "\t ":
            frames.append(line)
    flush()
    total = sum(counts.values())
    iteration = total - counts[SETUP] - counts[OUTSIDE]
    print(f"samples {total}: set-up {counts[SETUP]} ({100 * counts[SETUP] / total:.1f} %), "
          f"outside {counts[OUTSIDE]} ({100 * counts[OUTSIDE] / total:.1f} %), "
          f"outer iterations {iteration}")
    for name, _ in STAGES[1:]:
        print(f"  {name:54s} {counts[name]:6d}  {100 * counts[name] / max(iteration, 1):5.1f} %")
    if counts[SETUP]:
        print("set-up, by innermost frazil function (self + inlined Eigen):")
        for leaf, n in setup_leaf.most_common(8):
            print(f"  {100 * n / counts[SETUP]:5.1f} %  {leaf}")


if __name__ == "__main__":
    main()
