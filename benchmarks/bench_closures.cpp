// Cost of one cell evaluation of the ChialvoSundaresan closures
// (ChialvoSundaresanClosures::evaluateCell) with shearCorrection none (Table I)
// and shearRatio (beyond the paper, docs/model.md), interleaved in one run.
//
// The whole fluidisedBed time step (benchmarks/bench_kt.py --shear-correction)
// carries ~10 % of noise on the shared machine; this isolates the part the option
// changes. The header has no OpenFOAM types, so it compiles on its own:
//
//   g++ -O3 -std=c++14 -I src_cpp/kineticTheoryModels/ChialvoSundaresanClosures
//       benchmarks/bench_closures.cpp -o /tmp/bench_closures  &&  /tmp/bench_closures
//
// States: 6000 cells (the fluidisedBed mesh) with phi uniform in [0, 0.62], Theta
// log-uniform in [1e-6, 1e-1] m2/s2, gammaDot log-uniform in [1e-2, 1e2] 1/s,
// d = 3e-4 m, e = 0.8, mu = 0.3 (pseudo-random, fixed seed). Printed: ns per cell
// for each option (median of the rounds), their ratio and the share of cells with
// w < 1 (where the blend is evaluated).

#include "ChialvoSundaresanClosures.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace Foam::ChialvoSundaresanClosures;

static double run(const Constants& c, const std::vector<double>& phi,
                  const std::vector<double>& T, const std::vector<double>& gd,
                  double d, int sweeps, double& sink)
{
    const auto t0 = std::chrono::steady_clock::now();
    double acc = 0;
    for (int k = 0; k < sweeps; ++k)
    {
        for (std::size_t i = 0; i < phi.size(); ++i)
        {
            const Cell cell = evaluateCell(c, phi[i], T[i], gd[i], d);
            acc += cell.l.nuInertial + cell.l.GammaCoeff + cell.s.H + cell.l.kappa;
        }
    }
    const auto t1 = std::chrono::steady_clock::now();
    sink += acc;
    return std::chrono::duration<double, std::nano>(t1 - t0).count()
         /(double(sweeps)*double(phi.size()));
}

int main()
{
    const std::size_t n = 6000;
    const double d = 3e-4;
    std::mt19937_64 rng(104729);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> phi(n), T(n), gd(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        phi[i] = 0.62*u(rng);
        T[i] = std::pow(10.0, -6.0 + 5.0*u(rng));
        gd[i] = std::pow(10.0, -2.0 + 4.0*u(rng));
    }

    Constants none;
    none.e = 0.8;
    none.mu = 0.3;
    none.phic = 0.596;
    none.etas = 0.357;
    derive(none);
    none.shearCorrection = ShearCorrection::none;
    Constants ratio = none;
    ratio.shearCorrection = ShearCorrection::shearRatio;

    std::size_t blended = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        blended += evaluateCell(ratio, phi[i], T[i], gd[i], d).w < 1 ? 1 : 0;
    }

    double sink = 0;
    const int rounds = 21, sweeps = 200;
    std::vector<double> tn, tr;
    for (int r = 0; r < rounds; ++r)
    {
        if (r % 2 == 0)
        {
            tn.push_back(run(none, phi, T, gd, d, sweeps, sink));
            tr.push_back(run(ratio, phi, T, gd, d, sweeps, sink));
        }
        else
        {
            tr.push_back(run(ratio, phi, T, gd, d, sweeps, sink));
            tn.push_back(run(none, phi, T, gd, d, sweeps, sink));
        }
    }
    std::sort(tn.begin(), tn.end());
    std::sort(tr.begin(), tr.end());
    const double mn = tn[rounds/2], mr = tr[rounds/2];
    std::printf("cells %zu, w < 1 in %.1f %%; %d rounds of %d sweeps, interleaved\n",
                n, 100.0*double(blended)/double(n), rounds, sweeps);
    std::printf("evaluateCell none       %.1f ns/cell (fastest %.1f)\n", mn, tn[0]);
    std::printf("evaluateCell shearRatio %.1f ns/cell (fastest %.1f)\n", mr, tr[0]);
    std::printf("ratio shearRatio/none   %.3f; difference %.1f ns/cell = %.3f ms per "
                "evaluation of %zu cells\n", mr/mn, mr - mn, (mr - mn)*double(n)*1e-6, n);
    std::printf("(checksum %g)\n", sink);
    return 0;
}
