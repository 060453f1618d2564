/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cpmCloudFields

Description
    The seven per-particle fields of a CPM cloud, stored as OpenFOAM
    lagrangian files in <time>/lagrangian/<cloudName>/:

    \table
        File        | Class                  | Content
        positions   | Cloud<passiveParticle> | (x y z) -1, see cpmPositions
        U           | vectorField            | velocity [m/s]
        p           | scalarField            | pressure [Pa]
        rho         | scalarField            | density [kg/m^3]
        kind        | labelField             | 0 fluid, 1 wall (particleKind)
        freeSurface | labelField             | 1 on the free surface, else 0
        a           | vectorField            | acceleration of the last step [m/s^2]
                    |                        | (fluid; the wall's for wall particles)
    \endtable

    ParaView's OpenFOAM reader shows them as region lagrangian/<cloudName>
    (it also needs constant/polyMesh, see tankOutlineMesh).

    The bundle is itself a regIOobject registered to Time with AUTO_WRITE,
    while the seven fields are registered with NO_WRITE: runTime.write()
    therefore goes through writeObject() here, which stops with a
    FatalError if the sizes differ (ParaView silently drops fields whose
    length is not the particle count) and then writes all seven. Each file
    goes to the current time folder: regIOobject::writeObject moves the
    instance of objects registered to Time to time().timeName() on write.

    The bundle's own name, "<cloudName>Fields", only names the registry
    entry; no file of that name is written.

Usage
    \verbatim
        // new cloud, or restart from the start time's files if present
        cpm::cpmCloudFields cloud(runTime, IOobject::READ_IF_PRESENT);

        cloud.setSize(n);
        vectorField& x = cloud.positions();
        ...
        runTime.write();
    \endverbatim

    Reading: positions, U, p, rho and kind must exist (MUST_READ, or
    READ_IF_PRESENT when any of them exists); a missing freeSurface file is
    taken as all zeros, a missing a file as unknown (accelerationRead()
    false; the solver then starts from the tank's rigid-body motion).

    Every file read is checked, and any problem stops with a FatalIOError
    naming the file (full path) and what is wrong, with a normal exit
    status (OpenFOAM's parser errors, some of which abort(), are caught and
    re-issued):
      - a required file missing; no FoamFile header (empty or truncated
        file); a header class other than the field's;
      - a list that does not parse (garbage, truncated in the middle), a
        list count larger than the file, content after the list;
      - a list whose length is not that of positions ("U has 812 values,
        positions 1400");
      - a non-finite value (nan, inf; binary files) in positions, U, p, rho
        or a;
      - a kind value that is not a particleKind (0 fluid, 1 wall).
    freeSurface values are not checked: the solver recomputes them.

SourceFiles
    cpmCloudFields.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmCloudFields_H
#define cpm_cpmCloudFields_H

#include "cpmPositions.H"
#include "IOField.H"
#include "point.H"
#include "labelField.H"
#include "scalarField.H"
#include "Time.H"
#include "HashSet.H"

#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                       Class cpmCloudFields Declaration
\*---------------------------------------------------------------------------*/

class cpmCloudFields
:
    public regIOobject
{
public:

    //- The cloud name used by cpmSloshFoam: "cpmCloud"
    static const word defaultCloudName;


private:

    // Private Data

        //- Name of the cloud (subfolder of <time>/lagrangian)
        const word cloudName_;

        //- Whether the fields were read from files
        const bool read_;

        cpmPositions positions_;
        IOField<vector> U_;
        IOField<scalar> p_;
        IOField<scalar> rho_;
        IOField<label> kind_;
        IOField<label> freeSurface_;
        IOField<vector> a_;

        //- Whether a was read from a file
        bool aRead_;

        //- Names of the files read
        wordHashSet fieldRead_;

        //- The last step's velocity change over its time step, all of it
        //  (collisions and wall guard included; not written): what a
        //  parallel run's liquid state uses for (U^{n+1} - U^n)/dt, since
        //  its particles change process and order between steps
        vectorField stepAcceleration_;

        //- A parallel run's state of the next step, computed at the end of
        //  the last one where the serial run computes it at the start of
        //  the next (the particles change process and order in between):
        //  the density at x^n over the last step's neighbours (the
        //  incremental source's rho^n) and nu lap U^n with the last step's
        //  operators (the predictor's viscous term). Not written.
        scalarField oldDensity_;
        vectorField viscousTerm_;

        //- A parallel run's layout [owned fluid | ghost fluid | owned walls
        //  | ghost walls] (nOwnedFluid_ -1: a serial run, all owned), and
        //  its decomposition
        label nOwnedFluid_;
        label nGhostFluid_;
        label nOwnedWall_;
        const class cpmDecomposition* decomposition_;


    // Private Member Functions

        //- IOobject of one field file (not read by the field itself)
        static IOobject fieldIO
        (
            const Time& runTime,
            const word& cloudName,
            const word& fieldName
        );

        //- Whether to read, from the read option and the field files
        static bool readRequired
        (
            const Time& runTime,
            const word& cloudName,
            IOobject::readOption r
        );

        //- Read the list of the file of io with readList, after checking
        //  that the file exists and its header; FatalIOError naming the
        //  file on any problem
        void readFile
        (
            const regIOobject& io,
            const char* expectedClass,
            const std::function<bool(const word&)>& classOk,
            const std::function<void(Istream&)>& readList
        ) const;

        //- Read one field file (if not required: only if it exists)
        template<class Type>
        void readField(IOField<Type>& fld, const bool required);

        //- Read all files, then checkRead()
        void readFiles();

        //- FatalIOError naming the file on a length that is not that of
        //  positions, a non-finite value or a kind that is not one
        void checkRead() const;


public:

    //- Runtime type information
    TypeName("cpmCloudFields");


    // Constructors

        //- Construct empty (r = NO_READ, the default), or read from
        //  <runTime.timeName()>/lagrangian/<cloudName>/ (MUST_READ; or
        //  READ_IF_PRESENT: read when the positions file exists, else empty)
        explicit cpmCloudFields
        (
            const Time& runTime,
            IOobject::readOption r = IOobject::NO_READ,
            const word& cloudName = defaultCloudName
        );


    //- Destructor
    virtual ~cpmCloudFields() = default;


    // Member Functions

        //- Whether <runTime.timeName()>/lagrangian/<cloudName>/positions
        //  exists (whatever its content)
        static bool found
        (
            const Time& runTime,
            const word& cloudName = defaultCloudName
        );

        const word& cloudName() const
        {
            return cloudName_;
        }

        //- True if the fields came from files
        bool wasRead() const
        {
            return read_;
        }

        //- Number of particles (size of positions)
        label size() const
        {
            return positions_.size();
        }

        //- Resize all seven fields; new entries are zero (kind FLUID)
        void setSize(const label n);

        //- FatalError naming the fields whose size is not size()
        void checkSizes() const;

        // Direct access to the fields

            vectorField& positions() { return positions_.positions(); }
            const vectorField& positions() const
            {
                return positions_.positions();
            }

            vectorField& U() { return U_; }
            const vectorField& U() const { return U_; }

            scalarField& p() { return p_; }
            const scalarField& p() const { return p_; }

            scalarField& rho() { return rho_; }
            const scalarField& rho() const { return rho_; }

            labelField& kind() { return kind_; }
            const labelField& kind() const { return kind_; }

            labelField& freeSurface() { return freeSurface_; }
            const labelField& freeSurface() const { return freeSurface_; }

            vectorField& a() { return a_; }
            const vectorField& a() const { return a_; }

            //- Whether the accelerations were read (restart of a case
            //  that wrote them)
            bool accelerationRead() const { return aRead_; }

            //- (U^{n+1} - U^n)/dt of the last step (zero before the first
            //  step of a run; kept by parallel runs only)
            vectorField& stepAcceleration() { return stepAcceleration_; }
            const vectorField& stepAcceleration() const
            {
                return stepAcceleration_;
            }

            //- Parallel runs: rho^n and nu lap U^n for the next step
            scalarField& oldDensity() { return oldDensity_; }
            const scalarField& oldDensity() const { return oldDensity_; }
            vectorField& viscousTerm() { return viscousTerm_; }
            const vectorField& viscousTerm() const { return viscousTerm_; }


        // Parallel runs

            //- Set by cpmDomain after every change of the layout
            void setOwnership
            (
                const label nOwnedFluid,
                const label nGhostFluid,
                const label nOwnedWall,
                const cpmDecomposition* decomposition
            );

            //- Whether particle i is this process's (every one in a serial
            //  run); the ghosts are copies of other processes' particles
            bool owned(const label i) const
            {
                return
                    nOwnedFluid_ < 0
                 || i < nOwnedFluid_
                 || (
                        i >= nOwnedFluid_ + nGhostFluid_
                     && i < nOwnedFluid_ + nGhostFluid_ + nOwnedWall_
                    );
            }

            //- Whether a tank-frame location is in this process's box
            //  (always in a serial run)
            bool ownsPoint(const point& xTank) const;


        // The IO objects, e.g. for their instance() or objectPath()

            const cpmPositions& positionsIO() const { return positions_; }
            const IOField<vector>& UIO() const { return U_; }
            const IOField<scalar>& pIO() const { return p_; }
            const IOField<scalar>& rhoIO() const { return rho_; }
            const IOField<label>& kindIO() const { return kind_; }
            const IOField<label>& freeSurfaceIO() const
            {
                return freeSurface_;
            }


        // Write

            //- Not used: the fields write themselves
            virtual bool writeData(Ostream&) const
            {
                return true;
            }

            //- Check the sizes, then write the seven fields into
            //  <time().timeName()>/lagrangian/<cloudName>/ (a parallel
            //  run: the owned particles only)
            virtual bool writeObject
            (
                IOstream::streamFormat fmt,
                IOstream::versionNumber ver,
                IOstream::compressionType cmp,
                const bool valid
            ) const;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
