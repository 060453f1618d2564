/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cpmDomain

Description
    The particles of one process of a parallel run (mpirun -np N
    cpmSloshFoam -parallel) and their exchange with the others, through
    OpenFOAM's Pstream.

    Each process owns the particles whose tank-frame position is in its box
    of the decomposition (cpmDecomposition): its fluid particles migrate as
    they move, its wall particles never do. Between two steps the cloud
    holds only the owned particles, fluid first:

        [ owned fluid | owned walls ]

    which is what is written to processorN/<time>/lagrangian/cpmCloud and
    what the function objects see. At the start of a step expand() sends
    the fluid that left the box to its new owner and then copies every
    owned particle within the halo width of another box to that process:

        [ owned fluid | ghost fluid | owned walls | ghost walls ]

    The step is then computed on all of them (the ghosts' values far in
    the halo are wrong, the owned ones exact), the pressure equation is
    solved for the owned rows only (distributed, hypre), updateGhosts()
    gives the ghosts their owners' pressure, and strip() drops the ghosts.
    The halo is deep enough for one whole step to need no other exchange:
    the owned particles' shifting needs their neighbours' collided
    positions, those their neighbours' corrected positions, those their
    neighbours' operators and those their neighbours' predicted positions,
    four influence radii; plus what a particle can move in a step (less
    than L0 at the Courant numbers used). Measured against serial runs in
    tests/cases/parallel; design and costs: docs/parallel.md.

    The ghost walls of a process are the same at every step (the boxes are
    fixed in the tank frame), so their tank-frame positions and normals
    are set up once, by the solver's tankWalls::attach after distribute().

Usage
    system/decomposeParDict (cpmDecomposition), and optionally:
    \table
        Property        | Description                                  | Required | Default
        haloWidth       | depth of the ghost layer [L0]                | no       | 4 r_e/L0 + 1
        maxImbalance    | largest owned-fluid count over the mean, minus 1, before the boxes are re-cut | no | 0.2
    \endtable

SourceFiles
    cpmDomain.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmDomain_H
#define cpm_cpmDomain_H

#include "cpmDecomposition.H"
#include "cpmCloudFields.H"
#include "septernion.H"
#include "IOdictionary.H"
#include "argList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                         Class cpmDomain Declaration
\*---------------------------------------------------------------------------*/

class cpmDomain
{
    // Private Data

        //- system/decomposeParDict
        const IOdictionary dict_;

        cpmDecomposition decomp_;

        //- Ghost layer depth [m]
        scalar halo_;

        scalar maxImbalance_;

        label nOwnFluid_;
        label nGhostFluid_;
        label nOwnWall_;
        label nGhostWall_;

        //- Owned walls (index in the owned-wall block) each process needs
        //  as ghosts; fixed at distribute()
        List<labelList> wallSend_;

        //- Local indices (expanded layout) of the particles sent to each
        //  process at the last expand(), in the order sent
        List<DynamicList<label>> sendMap_;

        //- Number of ghost fluid / wall particles received from each
        //  process at the last expand() (blocks in process order)
        labelList nRecvFluid_;
        labelList nRecvWall_;

        //- Particles that arrived / left at the last expand()
        label nArrived_;
        label nLeft_;

        //- Re-cuts done
        label nRebalanced_;

        //- Traffic since the last takeTraffic(): non-empty messages sent,
        //  particles sent (migration and ghosts) and single values sent
        //  (ghost updates), and their bytes at the binary sizes
        mutable label nMessages_;
        mutable label nParticlesSent_;
        mutable label nValuesSent_;
        mutable scalar bytesSent_;


    // Private Member Functions

        //- Every particle of a cloud [fluid | walls] to the process whose
        //  box holds it; the cloud becomes [owned fluid | owned walls] (the
        //  fluid that stayed first, in its order; so are the walls).
        //  Returns the fluid count that stayed. withWalls false: the walls
        //  stay without a test (a step's migration)
        label sendToOwners
        (
            cpmCloudFields& cloud,
            label& nFluid,
            const septernion& T,
            const bool withWalls
        );

        //- Count one message of particles or values
        void count
        (
            const label nParticles,
            const label nValues,
            const label valueBytes = 0
        ) const;

        //- Gather the tank-frame positions of the given fluid particles on
        //  the master, cut there, and send the cuts to everyone
        void recut(const UList<point>& xTank);

        //- Build the ghosts of the owned particles of a stripped cloud
        void addGhosts
        (
            cpmCloudFields& cloud,
            label& nFluid,
            const septernion& T,
            const bool wallsOnly
        );


public:

    // Constructors

        //- Read system/decomposeParDict; FatalIOError if numberOfSubdomains
        //  is not the number of processes
        cpmDomain
        (
            const Time& runTime,
            const spaceInfo& space,
            const scalar L0,
            const scalar re
        );


    // Member Functions

        //- Whether this is a parallel run
        static bool active();

        const cpmDecomposition& decomposition() const { return decomp_; }
        scalar halo() const { return halo_; }

        label nOwnFluid() const { return nOwnFluid_; }
        label nGhostFluid() const { return nGhostFluid_; }
        label nOwnWall() const { return nOwnWall_; }
        label nGhostWall() const { return nGhostWall_; }

        //- Whether local particle i (expanded layout) is owned here
        bool owned(const label i) const
        {
            return
                i < nOwnFluid_
             || (
                    i >= nOwnFluid_ + nGhostFluid_
                 && i < nOwnFluid_ + nGhostFluid_ + nOwnWall_
                );
        }

        //- Cut the boxes and give every particle to its owner, then add the
        //  ghost walls: [owned fluid | owned walls | ghost walls]. holdsAll:
        //  every process holds the same whole cloud (generated), else each
        //  holds its own share (restart); T: the tank's pose at the cloud's
        //  time. nFluid: in, the fluid count held; out, the owned one.
        void distribute
        (
            cpmCloudFields& cloud,
            label& nFluid,
            const septernion& T,
            const bool holdsAll
        );

        //- Migrate and add the ghosts (a stripped cloud in, the expanded
        //  one out; nFluid: owned in, owned + ghost out)
        void expand
        (
            cpmCloudFields& cloud,
            label& nFluid,
            const septernion& T
        );

        //- Drop the ghosts (nFluid: out, the owned count)
        void strip(cpmCloudFields& cloud, label& nFluid);

        //- The owners' values to the ghosts (expanded layout)
        template<class Type>
        void updateGhosts(UList<Type>& f) const;

        //- Whether the owned-fluid share has drifted beyond maxImbalance
        //  (max over the mean; every process gets the same answer)
        bool imbalanced(scalar& ratio) const;

        void countRebalance() { ++nRebalanced_; }

        //- Particles that arrived / left at the last expand() (this process)
        label nArrived() const { return nArrived_; }
        label nLeft() const { return nLeft_; }

        //- The traffic of this process since the last call (messages,
        //  particles, values, bytes), then zero
        FixedList<scalar, 4> takeTraffic() const;

        //- Bytes of one particle in transit (10 fields, binary)
        static constexpr label particleBytes = 5*24 + 3*8 + 2*4;

        //- The log's description
        void writeInfo(Ostream& os) const;
};


//- A parallel run's processorN folder: created if missing; when it has no
//  time folder and the case itself has clouds in its time folders (a
//  serial run, or a parallel one gathered by cpmReconstructPar), the
//  latest of them becomes the processor folders' start: processor0 gets
//  its cloud, every processor its uniform/ (the time's state), so that
//  startFrom latestTime continues it on any number of processes
void prepareProcessorCase(const argList& args);


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "cpmDomainTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
