/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::sensorFace

Description
    The face of a wall-mounted pressure sensor of diameter D > 0 (cpmProbes
    'diameter'), in the tank frame: a disc of diameter D (2D: a segment of
    length D in the particles' plane) centred at the sensor location,
    perpendicular to the wall normal there, as a set of points and weights
    (by area, summing to 1) at which a point estimate is averaged.

    The normal is tankShape::wallNormal, first sampled at distance L0
    around the centre: if there is no wall within L0 along it (the point
    L0 into the wall must be outside the liquid domain, the point L0 back
    inside) the centre is not on a wall: onWall() is false and the face
    has no points (cpmProbes makes that a FatalIOError). Because that
    normal leans towards any other wall within L0 (28 deg for a sensor
    half a spacing above the bottom), the face's own normal is then
    sampled at 0.2 L0 around the point 0.1 L0 behind the face (found along
    the first normal by bisection): off the face plane, where the inside
    test of a direction along the face is decided by round-off (5.6 deg
    error in 2D), and seeing another wall only at a true edge.

    The face is sampled with a fixed rule (rule()):
      3D: nR rings at the Gauss-Legendre points in (r/R)^2 on [0, 1] (the
          area variable, so the Gauss weights are the area weights), times
          nS = 4 nR equally spaced spokes offset by half a spoke (no point
          on the two axes of the face), nR = max(2, ceil(D/L0)): 4 nR^2
          points, exact for polynomials of degree <= 7;
      2D: nG = max(4, 2 ceil(D/L0)) Gauss-Legendre points, exact to degree
          2 nG - 1 >= 7.
    The rule thus averages a linear function to its centre value and a
    quadratic one exactly (to round-off); what remains is the error of the
    point estimate itself (exact for a linear pressure field; in
    testFunctionObjects 0.5 to 0.7 % of the quadratic part of a quadratic
    one, from the bias of the linear fit). The rule is refined with D/L0
    (points about L0/2 apart radially, 0.8 L0 at the rim): the point
    estimate varies on the scale of the particle spacing, which a fixed
    16-point rule would alias on a large face. Face points that fail the
    same wall test (a face larger than the wall face it sits on, a tangent
    disc on a strongly curved wall) are counted (nOffWall()), for the
    warning of cpmProbes.

    Reads nothing; set up once, at the construction of the probes.

See also
    Foam::functionObjects::cpmProbes
    Foam::cpm::tankShape

SourceFiles
    sensorFace.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_sensorFace_H
#define cpm_sensorFace_H

#include "cpmTypes.H"
#include "pointField.H"
#include "scalarField.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

class tankShape;

/*---------------------------------------------------------------------------*\
                         Class sensorFace Declaration
\*---------------------------------------------------------------------------*/

class sensorFace
{
    // Private Data

        //- Whether the centre is on a wall face (else no points)
        bool onWall_;

        //- Unit normal of the face into the wall (zero: not on a wall)
        vector normal_;

        //- The face points (tank frame) and their weights (sum 1)
        pointField points_;
        scalarField weights_;

        //- Face points failing the wall test, and the largest distance
        //  of one of them from the centre [m]
        label nOffWall_;
        scalar maxOffWall_;


public:

    // Constructors

        //- Construct the face of diameter D (> 0) centred at the point
        //  centre (tank frame) of the tank, particle spacing L0
        sensorFace
        (
            const spaceInfo& space,
            const tankShape& tank,
            const point& centre,
            const scalar D,
            const scalar L0
        );


    // Member Functions

        //- Quadrature of a face of diameter D (> 0) perpendicular to the
        //  unit vector n (2D: a segment in the plane, n in it), spacing
        //  L0: offsets from the centre and weights (sum 1) are appended.
        //  The rule of the Description.
        static void rule
        (
            const spaceInfo& space,
            const vector& n,
            const scalar D,
            const scalar L0,
            DynamicList<vector>& offsets,
            DynamicList<scalar>& weights
        );

        bool onWall() const { return onWall_; }

        //- Unit normal into the wall (tank frame; zero: not on a wall)
        const vector& normal() const { return normal_; }

        //- Face points (tank frame)
        const pointField& points() const { return points_; }

        //- Weights of the face points (sum 1)
        const scalarField& weights() const { return weights_; }

        //- Number of face points further than L0 from the wall
        label nOffWall() const { return nOffWall_; }

        //- Largest distance from the centre of such a point [m]
        scalar maxOffWall() const { return maxOffWall_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
