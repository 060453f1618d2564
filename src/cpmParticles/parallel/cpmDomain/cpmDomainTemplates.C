/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.
\*---------------------------------------------------------------------------*/

#include "PstreamBuffers.H"
#include "UIndirectList.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::cpm::cpmDomain::updateGhosts(UList<Type>& f) const
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        UOPstream os(proc, pBufs);
        os << List<Type>(UIndirectList<Type>(f, sendMap_[proc]));
        count(0, sendMap_[proc].size(), sizeof(Type));
    }
    pBufs.finishedSends();

    label fluidAt = nOwnFluid_;
    label wallAt = nOwnFluid_ + nGhostFluid_ + nOwnWall_;
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        UIPstream is(proc, pBufs);
        List<Type> v;
        is >> v;
        const label nF = nRecvFluid_[proc];
        for (label k = 0; k < nF; ++k) f[fluidAt++] = v[k];
        for (label k = nF; k < v.size(); ++k) f[wallAt++] = v[k];
    }
}


// ************************************************************************* //
