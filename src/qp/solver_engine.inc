// The Goldfarb-Idnani engine of rcbf::qp::Solver (the method: solver.cpp, the details: docs/qp.md). Included twice
// by solver.cpp, into rcbf::qp::generic and, compiled for AVX2 + FMA, into rcbf::qp::avx2: everything in these files
// exists once per instruction set. The including namespace defines kEngineKernel and RCBF_QP_ENGINE_NATIVE_V4 (1: the
// four-double type is one AVX register). The parts, in the order they build on each other:
#include "engine_kernels.inc"    // 1 the four-double type; products, dot products, axpys of padded vectors
#include "engine_class.inc"      // 2 class Engine: the workspace (private) and the steps of solve()
#include "engine_setup.inc"      // 3 allocation; per solve H = L L', x0, Mt = [A; C; I] L^-T, bounds, thresholds
#include "engine_factor.inc"     // 4 M_A = Q1 R and R^-1: Gram-Schmidt of a candidate, add, drop (reflections)
#include "engine_recompute.inc"  // 5 (v, u) from the active set, x from v, refinement from the raw data
#include "engine_solve.inc"      // 6 solve(): GI's start, scan, step directions and lengths, steps; the result
