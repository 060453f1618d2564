/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cpmSettings

Description
    The case as the CPM solver and its function objects see it, read and
    checked once: the space (dimension, plane, L0), the influence radius,
    the wall layers, the liquid (rho0, nu), gravity, the tank and the fluid
    region, the speed limit and the time-step control. Registered on Time
    as "cpmSettings"; New() returns the registered one, or reads the case
    and registers it, so that the solver and every function object share
    one description with one set of checks.

    In 2D the out-of-plane component of g is zeroed.

Usage
    \table
        File                          | Entries
        constant/cpmProperties        | dimensions, planeNormal, spacing,
                                        influenceRadius (1.5-4, default
                                        2.1), wallLayers (auto or >= 1),
                                        speedLimit (default the speed of a
                                        free fall over ten tank sizes)
        constant/transportProperties  | rho (> 0), nu (>= 0)
        constant/g                    | value
        constant/tankProperties       | tank{}, fluid{}
        system/controlDict            | adjustTimeStep, maxCo (> 0),
                                        maxDeltaT
    \endtable
    An entry of these files that is none of the project's (at the top
    level: those above and the sub-dictionaries and switches of the models,
    see their headers) is a FatalIOError listing the valid ones; the models
    check their own sub-dictionaries the same way.

SourceFiles
    cpmSettings.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmSettings_H
#define cpm_cpmSettings_H

#include "cpmTypes.H"
#include "tankShape.H"
#include "fluidRegion.H"
#include "IOdictionary.H"
#include "regIOobject.H"
#include "uniformDimensionedFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                        Class cpmSettings Declaration
\*---------------------------------------------------------------------------*/

class cpmSettings
:
    public regIOobject
{
    // Private Data

        const Time& runTime_;

        IOdictionary cpmDict_;
        IOdictionary tankDict_;
        IOdictionary transportDict_;
        IOdictionary solutionDict_;

        spaceInfo space_;

        //- Influence radius [m]
        scalar re_;

        label nWallLayers_;

        //- Neighbours of a particle of the full lattice (within r_e)
        label nLattice_;

        scalar rho0_;
        scalar nu_;

        //- Gravity (out-of-plane component zeroed in 2D) [m/s^2]
        vector g_;

        autoPtr<tankShape> tank_;

        autoPtr<fluidRegion> fluid_;

        //- Fluid speed taken as a blow-up [m/s]
        scalar speedLimit_;

        bool adjustTimeStep_;
        scalar maxCo_;
        scalar maxDeltaT_;


    // Private Member Functions

        //- Read constant/<name> or system/<name>
        static IOobject dictIO
        (
            const Time& runTime,
            const word& name,
            const fileName& instance
        );

        //- The tank's bounds finite and its lattice below 1e9 points
        void checkTankSize() const;

        //- Entry wallLayers: auto or a positive integer
        label readWallLayers() const;


public:

    //- Runtime type information
    TypeName("cpmSettings");


    // Constructors

        //- Read and check the case (not registered: see New)
        explicit cpmSettings(const Time& runTime);


    // Selectors

        //- The settings registered on runTime, read and registered first
        //  if there are none yet
        static const cpmSettings& New(const Time& runTime);


    //- Destructor
    virtual ~cpmSettings() = default;


    // Member Functions

        const Time& time() const { return runTime_; }

        const dictionary& cpmDict() const { return cpmDict_; }
        const dictionary& tankDict() const { return tankDict_; }

        //- The sub-dictionary solvers.p of system/fvSolution
        const dictionary& pressureSolverDict() const;

        const spaceInfo& space() const { return space_; }
        scalar L0() const { return space_.L0; }

        //- Influence radius [m]
        scalar re() const { return re_; }

        label nWallLayers() const { return nWallLayers_; }

        //- Neighbours of a particle of the full lattice (within r_e)
        label nLattice() const { return nLattice_; }

        scalar rho0() const { return rho0_; }
        scalar nu() const { return nu_; }
        const vector& g() const { return g_; }

        //- Unit vector against gravity (z when g = 0)
        vector up() const;

        const tankShape& tank() const { return tank_(); }
        const fluidRegion& fluid() const { return fluid_(); }

        scalar speedLimit() const { return speedLimit_; }

        bool adjustTimeStep() const { return adjustTimeStep_; }
        scalar maxCo() const { return maxCo_; }
        scalar maxDeltaT() const { return maxDeltaT_; }

        //- Lattice volume of one particle: L0^3, or L0^2 in 2D
        scalar particleVolume() const;

        //- Every enabled function object of controlDict's functions was
        //  constructed: OpenFOAM only warns of an unknown type or of an
        //  entry that is not a dictionary and runs without it. Called
        //  before the first step, once the function objects are started.
        void checkFunctions() const;

        //- Log the space, liquid and gravity
        void writeInfo(Ostream& os) const;

        //- Nothing to write
        virtual bool writeData(Ostream&) const { return true; }
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
