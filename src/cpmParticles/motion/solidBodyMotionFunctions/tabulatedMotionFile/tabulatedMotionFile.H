/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::solidBodyMotionFunctions::tabulatedMotionFile

Description
    Measured 6-DoF tank motion from a plain column file (the paper drives
    its simulations with the measured motions):

        # t   x   y   z   roll   pitch   yaw
        0     0   0   0   0      0       0
        0.01  ...

    One row per line, 7 numbers separated by blanks, tabs, commas or
    semicolons; empty lines and lines starting with '#' or '//' are
    skipped; the times must increase strictly. x y z is the displacement
    of CofG, roll pitch yaw the rotations about the x, y and z axes, so

        x = Q (x0 - CofG) + CofG + (x y z),
        Q = R_a R_b R_c   for rotationOrder abc (e.g. xyz: Rx Ry Rz)

    that is the rotations are made about the body's axes in the order
    a, b, c (xyz: roll about x first, then pitch about the rolled y, then
    yaw), equivalently about the fixed axes in the order c, b, a. With
    rotationOrder xyz, angleUnits degrees and the same CofG this is the
    motion OpenFOAM's tabulated6DoFMotion makes of the same table (its
    quaternion::XYZ), apart from the interpolation.

    Interpolation (per column, angles as Euler angles):
      - spline (default): natural cubic spline, C2, so the acceleration the
        wall condition needs is continuous (OpenFOAM's tabulated6DoFMotion
        uses a C1 Catmull-Rom spline whose acceleration jumps at the rows);
        it passes through every row; end second derivatives zero.
      - linear: piecewise linear; the velocity jumps at every row, so a
        finite-difference acceleration has spikes there. For tables that
        are already fine in time only.

    Outside the table's time range (beyond a round-off tolerance of 1e-10
    of the range) a FatalError names the file and the range; cpmSloshFoam
    checks before its first step that the table covers startTime to
    endTime (as it does for tabulated6DoFMotion tables).

    Part of OpenFOAM's own solidBodyMotionFunction table (libcpmParticles),
    so interFoam can use it with libs ("libcpmParticles.so").

Usage
    \table
        Property      | Description                         | Required | Default
        solidBodyMotionFunction | tabulatedMotionFile       | yes      |
        file          | the column file (expanded: \<constant\>, $FOAM_CASE) | yes |
        CofG          | centre of rotation, reference pose [m] | yes   |
        angleUnits    | degrees or radians                  | no       | degrees
        lengthUnits   | m, dm, cm or mm                     | no       | m
        lengthScale   | factor to metres (instead of lengthUnits) | no |
        rotationOrder | xyz xzy yxz yzx zxy zyx (see above) | no       | xyz
        interpolation | spline or linear                    | no       | spline
    \endtable

    \verbatim
    solidBodyMotionFunction tabulatedMotionFile;
    tabulatedMotionFileCoeffs
    {
        file            "<constant>/motion.dat";
        CofG            (0 0 -0.14949);
        angleUnits      degrees;
        lengthUnits     mm;
        rotationOrder   xyz;
    }
    \endverbatim

SourceFiles
    tabulatedMotionFile.C

\*---------------------------------------------------------------------------*/

#ifndef tabulatedMotionFile_H
#define tabulatedMotionFile_H

#include "solidBodyMotionFunction.H"
#include "quaternion.H"
#include "scalarField.H"
#include "FixedList.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidBodyMotionFunctions
{

/*---------------------------------------------------------------------------*\
                     Class tabulatedMotionFile Declaration
\*---------------------------------------------------------------------------*/

class tabulatedMotionFile
:
    public solidBodyMotionFunction
{
public:

    enum class angleUnitType { degrees, radians };

    static const Enum<angleUnitType> angleUnitTypeNames;

    enum class lengthUnitType { m, dm, cm, mm };

    static const Enum<lengthUnitType> lengthUnitTypeNames;

    //- rotationOrder abc: Q = R_a R_b R_c
    enum class rotationOrderType { xyz, xzy, yxz, yzx, zxy, zyx };

    static const Enum<rotationOrderType> rotationOrderTypeNames;

    enum class interpolationType { spline, linear };

    static const Enum<interpolationType> interpolationTypeNames;


private:

    // Private Data

        //- The expanded file name
        fileName file_;

        vector CofG_;

        //- Times of the rows
        scalarField times_;

        //- x y z [m] and roll pitch yaw [rad], one field per column
        FixedList<scalarField, 6> values_;

        //- Second derivatives of the spline, per column (empty: linear)
        FixedList<scalarField, 6> curvature_;

        //- Axes (0 1 2) in the order of rotationOrder
        FixedList<label, 3> axisOrder_;

        bool spline_;


    // Private Member Functions

        //- Read the rows and convert to m and rad
        void readTable(const scalar lengthScale, const scalar angleScale);

        //- Natural cubic spline second derivatives of every column
        void makeSpline();

        //- No copy construct
        tabulatedMotionFile(const tabulatedMotionFile&) = delete;

        //- No copy assignment
        void operator=(const tabulatedMotionFile&) = delete;


public:

    //- Runtime type information
    TypeName("tabulatedMotionFile");


    // Constructors

        tabulatedMotionFile
        (
            const dictionary& SBMFCoeffs,
            const Time& runTime
        );

        virtual autoPtr<solidBodyMotionFunction> clone() const;


    //- Destructor
    virtual ~tabulatedMotionFile() = default;


    // Member Functions

        const fileName& file() const
        {
            return file_;
        }

        scalar startTime() const
        {
            return times_.first();
        }

        scalar endTime() const
        {
            return times_.last();
        }

        //- Interpolated row at t: x y z [m], roll pitch yaw [rad]
        //  (FatalError outside the table's time range)
        FixedList<scalar, 6> values(const scalar t) const;

        //- Transformation of the interpolated row at t
        septernion transformation(const scalar t) const;

        //- Transformation at the current time of the Time given
        virtual septernion transformation() const;

        virtual bool read(const dictionary& SBMFCoeffs);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidBodyMotionFunctions
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
