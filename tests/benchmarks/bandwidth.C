/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Description
    Benchmark helper of tests/benchmarks/stepTimes (not part of the solver):
    the machine's streaming memory bandwidth with OpenMP_NUM_THREADS threads,
    the best of 5 passes of a read (sum) and of a triad (a = b + s c) over
    arrays of 2^27 doubles (1 GB each, far beyond any cache). Prints
        bandwidth read <GB/s> triad <GB/s>
    The phases' lower bounds of stepTimes are the bytes a phase must move
    divided by this bandwidth.

    Built by stepTimes with: g++ -O3 -fopenmp bandwidth.C

\*---------------------------------------------------------------------------*/

#include <chrono>
#include <cstdio>
#include <vector>

int main()
{
    const long n = 1L << 27;
    std::vector<double> a(n), b(n), c(n);

    #pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        a[i] = 0;
        b[i] = 1.0 + 1e-9*i;
        c[i] = 2.0 - 1e-9*i;
    }

    double bestRead = 1e30, bestTriad = 1e30, sink = 0;
    for (int pass = 0; pass < 5; ++pass)
    {
        auto t0 = std::chrono::steady_clock::now();
        double s = 0;
        #pragma omp parallel for simd schedule(static) reduction(+:s)
        for (long i = 0; i < n; ++i)
        {
            s += b[i];
        }
        auto t1 = std::chrono::steady_clock::now();
        #pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i)
        {
            a[i] = b[i] + 0.5*c[i];
        }
        auto t2 = std::chrono::steady_clock::now();
        sink += s + a[n/2];
        const double tr = std::chrono::duration<double>(t1 - t0).count();
        const double tt = std::chrono::duration<double>(t2 - t1).count();
        if (tr < bestRead) bestRead = tr;
        if (tt < bestTriad) bestTriad = tt;
    }

    const double bytes = 8.0*n;
    std::printf
    (
        "bandwidth read %.2f triad %.2f (check %g)\n",
        bytes/bestRead*1e-9, 3*bytes/bestTriad*1e-9, sink
    );
    return 0;
}
