/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::functionObjects::cpmProbes

Group
    grpCpmFunctionObjects

Description
    Pressure probes of a CPM cloud, fixed to the tank (positions in tank
    coordinates, moved with the tank pose, see cpmCaseInfo) or to the
    global frame (fixedToTank no). Mesh-free: needs only the Time and the
    registered cloud. Sampled at every execute(), i.e. every time step
    with the default executeControl timeStep; writeControl has no effect
    (each sample is written when taken, so no step is lost).

    Output, in the format of OpenFOAM's probes function object:
      postProcessing/<name>/<startTime>/p           pressure [Pa]
      postProcessing/<name>/<startTime>/nParticles  particles in the
                                                    estimate (0: dry)
    headed
    \verbatim
        # Probe 0 (x y z)  # name
        # Probe 1 (x y z)  # name
        #       Probe             0             1
        #        Time
    \endverbatim
    with the locations as given (tank coordinates unless fixedToTank no)
    and, when 'names' is given, the name as a trailing comment (OpenFOAM
    puts its "  # Not Found" there).

    Pressure estimate at a point x (global position of the probe):
      1. Wet or dry: the liquid fraction alpha(x) of cpmCaseInfo (fluid
         kernel sum over the part of the kernel not taken by wall
         particles). alpha < 1/2, in particular no fluid particle within
         r_e (a dry sensor), gives p = 0 and nParticles = 0: the point is
         in the air, where the gauge pressure is zero. Without this test a
         point just above the free surface would read the (negative)
         extrapolation of the hydrostatic field.
      2. Wet: a first-order weighted least-squares fit
             p(y) ~ c0 + c . (y - x)/L0
         through the pressures of all fluid AND wall particles within r_e
         of x, weights the Wendland C2 kernel; p(x) = c0. Wall particles
         with no fluid particle within r_e are left out: they have no
         wall condition (no pressure equation; the solver sets them to
         0), which matters at wall edges and corners. The fit
         reproduces any linear field exactly, whatever the particle
         distribution, so hydrostatic pressure (also in an accelerated
         frame) is exact anywhere, next to the free surface included. If
         the 3x3 (2D) or 4x4 (3D) normal matrix is singular (smallest over
         largest eigenvalue below 1e-8: too few or collinear particles)
         the Shepard mean sum w p/sum w is used instead.

    Wall-mounted sensors (a point on the inner face of a wall): the same
    fit, which there is an interpolation across the wall rather than an
    extrapolation, because the wall particles carry the pressure of the
    generalised wall condition (see pressureEquation): the fluid pressure
    continued into the wall along the hydrostatic gradient rho0 (g - a_w).
    Fluid and wall values together thus form a field that is linear
    across the wall face to first order, and the fit at the face gives
    the wall pressure. The alternatives were rejected because:
      - a distance-weighted mean of first-layer wall particles reads the
        pressure half a spacing behind the face, off by
        rho0 (g - a_w).n L0/2 wherever that is not zero (e.g. by
        rho0 g L0/2 on the bottom: 4 % of the pressure 100 mm deep at
        L0 = 8 mm), and is noisy by itself;
      - a fluid-only fit extrapolates half a spacing beyond its data on a
        one-sided stencil, which amplifies the particle noise.
    The number of particles used (written to nParticles) is, on the
    undisturbed lattice with r_e = 2.1 L0, 33-40 (3D) / 13-14 (2D) at an
    interior point and 30-36 (3D) / 12-16 (2D) on a wall face or a wall
    edge (fluid plus the wall particles of both layers that have fluid
    neighbours; testFunctionObjects).

Usage
    \verbatim
    functions
    {
        pressureSensors
        {
            type            cpmProbes;
            libs            ("libcpmParticles.so");
            probeLocations  ((0 0.02 0.1) (0 0.2 0.1));
            names           (P1 P2);        // optional
            fixedToTank     yes;            // optional
        }
    }
    \endverbatim

    \table
        Property       | Description                       | Required | Default
        type           | cpmProbes                         | yes |
        probeLocations | list of points [m]                | yes |
        names          | one word per probe                | no  | none
        fixedToTank    | locations in tank coordinates     | no  | yes
        cloud          | name of the cloud                 | no  | cpmCloud
    \endtable
    plus the usual function object controls (executeControl etc.).

See also
    Foam::probes (OpenFOAM's, which needs a mesh)
    Foam::cpm::cpmCaseInfo

SourceFiles
    cpmProbes.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_cpmProbes_H
#define functionObjects_cpmProbes_H

#include "timeFunctionObject.H"
#include "cpmCaseInfo.H"
#include "OFstream.H"
#include "pointField.H"
#include "wordList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class cpmProbes Declaration
\*---------------------------------------------------------------------------*/

class cpmProbes
:
    public timeFunctionObject
{
    // Private Data

        cpm::cpmCaseInfo info_;

        //- Locations as given (tank frame unless !fixedToTank_)
        pointField locations_;

        //- Optional names
        wordList names_;

        bool fixedToTank_;

        //- Output files
        autoPtr<OFstream> pFile_;
        autoPtr<OFstream> nFile_;

        //- Work arrays (global locations, results)
        pointField xGlobal_;
        scalarField pValue_;
        labelList nUsed_;

        //- Per probe: the particles within 2 r_e (only grows)
        List<DynamicList<label>> near_;


    // Private Member Functions

        //- Open one output file and write the probes header
        autoPtr<OFstream> openFile(const fileName& dir, const word& field)
            const;

        //- Pressure at x and the number of particles used
        scalar sample
        (
            const cpm::cpmCloudFields& cloud,
            const point& x,
            DynamicList<label>& near,
            label& nUsed
        ) const;


        //- No copy construct
        cpmProbes(const cpmProbes&) = delete;

        //- No copy assignment
        void operator=(const cpmProbes&) = delete;


public:

    //- Runtime type information
    TypeName("cpmProbes");


    // Constructors

        cpmProbes
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~cpmProbes() = default;


    // Member Functions

        //- Read the probe settings (the locations cannot change)
        virtual bool read(const dictionary& dict);

        //- Sample and write one row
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
