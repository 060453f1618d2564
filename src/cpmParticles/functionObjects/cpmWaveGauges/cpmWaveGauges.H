/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::functionObjects::cpmWaveGauges

Group
    grpCpmFunctionObjects

Description
    Wave gauges of a CPM cloud: the free-surface elevation along straight
    lines fixed to the tank (as a wire gauge mounted on the tank; lines in
    tank coordinates, moved with the tank pose, see cpmCaseInfo) or to the
    global frame (fixedToTank no), every execute(), i.e. every time step
    with the default executeControl timeStep; writeControl has no effect.

    A gauge is given either as (x y), the vertical line at tank-frame x, y
    from the bottom to the top of the tank's bounding box (needs g along
    -z), or by its two ends ((x y z0) (x y z1)), from start to end (any
    direction).

    Elevation h: the distance along the line from its start to the free
    surface, where the surface is the level alpha = 1/2 of the liquid
    fraction of cpmCaseInfo, the counterpart of interfaceHeight's
    alpha = 1/2:
      1. the fluid and wall particles within r_e of the line are gathered
         once per gauge and step, from the cells along the line of the
         cloud's particleSearch (binned at the current positions once per
         step): O(particles near the line), not O(N);
      2. method crossing (default): alpha is sampled every L0/4 from the
         line's end down; h is the first (highest) crossing of 1/2, solved
         for within the two samples around it;
         method integral (as OpenFOAM's interfaceHeight): h is the
         integral of alpha along the line, so that spray above the surface
         adds only its own small liquid fraction (the two compared:
         docs/functionObjects.md);
      3. h = 0 if alpha stays below 1/2 (dry gauge), h = line length if it
         is above 1/2 at the end (submerged gauge).
    alpha accounts for the wall particles, so a gauge next to or on a wall
    face reads the same as one in the open (the wall takes a part of the
    kernel; see cpmCaseInfo). The level is continuous in the particle
    positions (no jumps of a particle spacing as with "the highest
    particle near the line"), and lone droplets or pairs above the surface
    (alpha below 0.48) are ignored; a connected sheet or blob of liquid
    above the surface is, as for a real gauge, read as the surface. The
    level is found by regula falsi inside the bracketing L0/4 interval, so
    it does not depend on where the samples fall (accuracy on a flat
    lattice surface: docs/functionObjects.md).

    With 'relative yes' the output is h - h0, h0 the still level of each
    gauge: from the entry stillLevel (the tank-frame z of the still
    surface; h0 = (stillLevel - z_start)/e_z along the line's direction e)
    if given, else measured on the particles when the function object is
    constructed (the initial state at the start time, or at the first
    execute() if no cloud was registered yet).

    Output, like OpenFOAM's interfaceHeight (height.dat):
      postProcessing/<name>/<startTime>/height.dat
    \verbatim
        # Location 0    : (x y z0) (x y z1)  P1
        # h             : Free-surface elevation above the location start [m]
        # Location      0       1
        # Time          h       h
        0.001   0.150012   0.149996
    \endverbatim

Usage
    \verbatim
    functions
    {
        waveGauges
        {
            type        cpmWaveGauges;
            libs        ("libcpmParticles.so");
            gauges      ((0.01 0.2) (0.3 0.01));
            // or       (((0.01 0.2 0) (0.01 0.2 0.37)) ...);
            names       (E1 E2);        // optional
            relative    no;             // optional
        }
    }
    \endverbatim

    \table
        Property    | Description                          | Required | Default
        type        | cpmWaveGauges                        | yes |
        gauges      | list of (x y) or of ((x y z) (x y z)) | yes |
        names       | one word per gauge                   | no  | none
        fixedToTank | lines in tank coordinates            | no  | yes
        relative    | write h - h0 (still level)           | no  | no
        stillLevel  | tank-frame z of the still surface [m] | no  | measured
        method      | crossing or integral (Description)   | no  | crossing
        cloud       | name of the cloud                    | no  | cpmCloud
    \endtable
    plus the usual function object and writeFile controls (writePrecision).
    The case (L0, r_e, g, the tank) is the solver's: cpmSettings.

See also
    Foam::functionObjects::interfaceHeight (OpenFOAM, needs a mesh)
    Foam::cpm::cpmCaseInfo
    Foam::cpm::particleSearch

SourceFiles
    cpmWaveGauges.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_cpmWaveGauges_H
#define functionObjects_cpmWaveGauges_H

#include "timeFunctionObject.H"
#include "writeFile.H"
#include "cpmCaseInfo.H"
#include "Pair.H"
#include "wordList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class cpmWaveGauges Declaration
\*---------------------------------------------------------------------------*/

class cpmWaveGauges
:
    public timeFunctionObject,
    public writeFile
{
    // Private Data

        cpm::cpmCaseInfo info_;

        //- Line ends as given (tank frame unless !fixedToTank_)
        List<Pair<point>> lines_;

        wordList names_;

        bool fixedToTank_;

        bool relative_;

        //- Level as the integral of alpha along the line (interfaceHeight
        //  style) instead of the highest crossing of 1/2 (default)
        bool integral_;

        //- Still level per gauge (height above the start)
        scalarField h0_;

        //- Whether h0_ is still to be measured
        bool measureH0_;

        //- Work arrays: the particles near one line (index, axial
        //  coordinate, squared distance from the line, fluid or not)
        DynamicList<label> near_;
        DynamicList<scalar> s_;
        DynamicList<scalar> r2_;
        DynamicList<bool> fluid_;

        scalarField h_;


    // Private Member Functions

        //- Read the gauges entry in either form
        void readLines(const dictionary& dict);

        //- Elevation along every line for the current cloud and pose
        void measure(const cpm::particleSearch& search, scalarField& h);

        //- Elevation along the global line a -> b
        scalar elevation
        (
            const cpm::particleSearch& search,
            const point& a,
            const point& b
        );

        void writeFileHeader();


        //- No copy construct
        cpmWaveGauges(const cpmWaveGauges&) = delete;

        //- No copy assignment
        void operator=(const cpmWaveGauges&) = delete;


public:

    //- Runtime type information
    TypeName("cpmWaveGauges");


    // Constructors

        cpmWaveGauges
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~cpmWaveGauges() = default;


    // Member Functions

        //- Read the settings (the lines cannot change)
        virtual bool read(const dictionary& dict);

        //- Measure and write one row
        virtual bool execute();

        //- Nothing: execute() writes
        virtual bool write();

        //- The elevations of the last execute() above the line starts
        //  (not relative to the still level), per gauge [m]
        const scalarField& heights() const { return h_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
