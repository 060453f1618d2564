/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Description
    OpenMP-parallel BLAS-1 kernels on contiguous scalar arrays, shared by
    the Krylov solvers of the pressure Poisson equation.

    Small vectors run serially: below a few thousand entries the cost of
    waking the thread team exceeds the work.

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmVectorOps_H
#define cpm_cpmVectorOps_H

#include "scalar.H"
#include "label.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace vectorOps
{

//- Vectors shorter than this are processed serially
static const label ompMinSize = 4096;

//- a . b
inline scalar dot(const label n, const scalar* a, const scalar* b)
{
    scalar s = 0;
    #pragma omp parallel for reduction(+:s) schedule(static) if(n > ompMinSize)
    for (label i = 0; i < n; ++i)
    {
        s += a[i]*b[i];
    }
    return s;
}

//- ||a||_2
inline scalar norm2(const label n, const scalar* a)
{
    return std::sqrt(dot(n, a, a));
}

//- y += alpha x
inline void axpy(const label n, const scalar alpha, const scalar* x, scalar* y)
{
    #pragma omp parallel for schedule(static) if(n > ompMinSize)
    for (label i = 0; i < n; ++i)
    {
        y[i] += alpha*x[i];
    }
}

//- y = x + beta y
inline void xpby(const label n, const scalar* x, const scalar beta, scalar* y)
{
    #pragma omp parallel for schedule(static) if(n > ompMinSize)
    for (label i = 0; i < n; ++i)
    {
        y[i] = x[i] + beta*y[i];
    }
}

//- y = alpha x
inline void scaleCopy
(
    const label n,
    const scalar alpha,
    const scalar* x,
    scalar* y
)
{
    #pragma omp parallel for schedule(static) if(n > ompMinSize)
    for (label i = 0; i < n; ++i)
    {
        y[i] = alpha*x[i];
    }
}

//- y = x
inline void copy(const label n, const scalar* x, scalar* y)
{
    #pragma omp parallel for schedule(static) if(n > ompMinSize)
    for (label i = 0; i < n; ++i)
    {
        y[i] = x[i];
    }
}

//- y = 0
inline void zero(const label n, scalar* y)
{
    #pragma omp parallel for schedule(static) if(n > ompMinSize)
    for (label i = 0; i < n; ++i)
    {
        y[i] = 0;
    }
}


} // End namespace vectorOps
} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
