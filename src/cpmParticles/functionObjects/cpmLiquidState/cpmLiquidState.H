/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::functionObjects::cpmLiquidState

Group
    grpCpmFunctionObjects

Description
    Integrated quantities of the liquid of a CPM cloud, one row per
    execute(), i.e. every time step with the default executeControl
    timeStep (writeControl has no effect), in
      postProcessing/<name>/<startTime>/liquidState.dat

    Every fluid particle has the lattice mass m = rho0 V0, V0 = L0^3
    (3D), or L0^2 per unit depth (2D: then forces are per unit depth
    [N/m], moments [N], energies [J/m], volumes [m^2]); see cpmCaseInfo.
    Positions and velocities of the cloud are global (inertial); T is the
    tank pose (tank frame to global) at the current time.

    Columns (the header names each with its unit):
      - xG_tank, xG: centre of gravity of the liquid (mean fluid particle
        position), in tank coordinates (T^-1 xG) and global;
      - F: force of the liquid on the tank, from the momentum balance of
        the liquid, whose only external forces are gravity and the walls:
            F = sum_fluid m (g - a_i),   a_i = (U_i - U_i,prev)/(t - t_prev)
        with U_prev the velocities of the previous execute() (at the first
        one, of the initial cloud when the object was constructed; if
        there was none, or the particle count changed, a_i = 0 for that
        row). At rest F = M g exactly. Global axes;
      - M: moment of the liquid on the tank about the tank's centre of
        gravity c = T CofG: sum_fluid (x_i - c) ^ m (g - a_i), global
        axes;
      - F_tank, M_tank: F and M in the tank's axes;
      - volume: sum over fluid particles of m/rho_i = V0 rho0/rho_i for
        particles inside the liquid, V0 for free-surface particles
        (freeSurface = 1), whose kernel sum, and hence rho_i, is truncated
        by the missing neighbours rather than by any expansion (on the
        undisturbed lattice rho_i is well below rho0 there, so m/rho_i
        would overcount it);
      - densityError: mean |rho_i - rho0|/rho0 over the same inside
        particles (free-surface ones excluded for the same reason);
      - kineticEnergy: sum_fluid m |U_i|^2/2 (global velocities);
      - nFluid: number of fluid particles;
      - nOutside: fluid particles outside the tank (tank-frame position
        not inside the tank shape of constant/tankProperties).

Usage
    \verbatim
    functions
    {
        liquid
        {
            type    cpmLiquidState;
            libs    ("libcpmParticles.so");
            CofG    (0.275 0.2 0.1);    // tank coordinates [m]
        }
    }
    \endverbatim

    \table
        Property | Description                          | Required | Default
        type     | cpmLiquidState                       | yes |
        CofG     | tank's centre of gravity, tank frame | yes |
        cloud    | name of the cloud                    | no  | cpmCloud
    \endtable
    plus the usual function object and writeFile controls (writePrecision).
    The case (L0, rho0, g, the tank) is the solver's: cpmSettings.

SourceFiles
    cpmLiquidState.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_cpmLiquidState_H
#define functionObjects_cpmLiquidState_H

#include "timeFunctionObject.H"
#include "writeFile.H"
#include "cpmCaseInfo.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class cpmLiquidState Declaration
\*---------------------------------------------------------------------------*/

class cpmLiquidState
:
    public timeFunctionObject,
    public writeFile
{
    // Private Data

        cpm::cpmCaseInfo info_;

        //- Tank's centre of gravity in tank coordinates
        point CofG_;

        //- Velocities and time of the previous sample
        vectorField Uprev_;
        scalar tPrev_;
        bool havePrev_;


    // Private Member Functions

        //- Keep the velocities and time of the cloud for the next step
        void storePrevious(const cpm::cpmCloudFields& cloud);

        void writeFileHeader();


        //- No copy construct
        cpmLiquidState(const cpmLiquidState&) = delete;

        //- No copy assignment
        void operator=(const cpmLiquidState&) = delete;


public:

    //- Runtime type information
    TypeName("cpmLiquidState");


    // Constructors

        cpmLiquidState
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~cpmLiquidState() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Compute and write one row (a second call at the same time
        //  writes nothing)
        virtual bool execute();

        //- Nothing: execute() writes
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
