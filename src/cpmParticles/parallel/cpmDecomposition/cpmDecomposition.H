/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cpmDecomposition

Description
    The split of the tank into the subdomains of a parallel run, read from
    system/decomposeParDict as OpenFOAM's decomposePar reads it, applied to
    the particles' positions in the tank frame (the walls never change
    subdomain; the liquid does, by migration).

    Methods (the two of OpenFOAM's geometric ones):
      - simple:       n (nx ny nz): nx slabs along x with equal numbers of
                      fluid particles, likewise ny along y and nz along z,
                      each axis cut independently (a tensor grid of boxes);
      - hierarchical: the same counts, cut one after the other in the order
                      given (xyz by default): the y cuts of each x slab
                      balance that slab, and so on, so every box holds the
                      same number of fluid particles at the cut.

    The cuts are placed at particle-count quantiles of the fluid particles
    given to cut(); owner() and distance() then need no communication.

Usage
    system/decomposeParDict:
    \table
        Property            | Description                         | Required | Default
        numberOfSubdomains  | the number of processes of the run  | yes      |
        method              | simple or hierarchical              | yes      |
        coeffs              | sub-dictionary (or simpleCoeffs / hierarchicalCoeffs) | yes |
    \endtable
    coeffs:
    \table
        Property | Description                                   | Required | Default
        n        | subdomains along x, y and z; product = numberOfSubdomains; 1 along a 2D case's normal | yes |
        order    | hierarchical only: xyz, xzy, yxz, yzx, zxy or zyx | no | xyz
    \endtable
    OpenFOAM's other entries (delta, distributed, roots) are accepted and
    not used.

SourceFiles
    cpmDecomposition.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmDecomposition_H
#define cpm_cpmDecomposition_H

#include "cpmTypes.H"
#include "IOdictionary.H"
#include "pointField.H"
#include "Vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                      Class cpmDecomposition Declaration
\*---------------------------------------------------------------------------*/

class cpmDecomposition
{
public:

    enum class methodType { simple, hierarchical };

    static const Enum<methodType> methodNames;


private:

    // Private Data

        label nDomains_;

        methodType method_;

        //- Subdomains along x, y, z
        Vector<label> n_;

        //- The axes in the order they are cut (simple: x y z)
        FixedList<direction, 3> order_;

        //- Cut positions. simple: cuts_[axis] (n[axis] - 1 values).
        //  hierarchical: cuts of the first axis in cuts_[0]; of the second
        //  axis in slab i of the first, cuts_[1][i*(n1 - 1) + k]; of the
        //  third in box (i, j), cuts_[2][(i*n1 + j)*(n2 - 1) + k]
        FixedList<scalarList, 3> cuts_;


    // Private Member Functions

        //- The cut values that split the sorted coordinates v into m parts
        //  of equal counts
        static void quantileCuts
        (
            List<scalar>& v,
            const label m,
            scalarList& cuts,
            const label offset
        );

        //- Index (0 .. m - 1) of coordinate c among m - 1 cuts from start
        static label slab
        (
            const scalar c,
            const scalarList& cuts,
            const label start,
            const label m
        );

        //- Interval [lo, hi] of slab s among the m - 1 cuts from start
        static void interval
        (
            const scalarList& cuts,
            const label start,
            const label m,
            const label s,
            scalar& lo,
            scalar& hi
        );

        //- The three slab indices of a domain (in cut order)
        FixedList<label, 3> slabsOf(const label domain) const;


public:

    // Constructors

        //- From system/decomposeParDict (read by cpmDomain); FatalIOError
        //  on a missing or inconsistent entry; the space's 2D normal may
        //  not be split
        cpmDecomposition(const dictionary& dict, const spaceInfo& space);


    // Member Functions

        label nDomains() const { return nDomains_; }
        methodType method() const { return method_; }
        const Vector<label>& n() const { return n_; }

        //- Place the cuts at the count quantiles of the given tank-frame
        //  fluid positions (all of them: the caller gathers)
        void cut(const UList<point>& xFluid);

        //- Set the cuts from another decomposition's (sent by the master)
        const FixedList<scalarList, 3>& cuts() const { return cuts_; }
        void setCuts(const FixedList<scalarList, 3>& c) { cuts_ = c; }

        //- The subdomain of a tank-frame position
        label owner(const point& x) const;

        //- Distance from a tank-frame position to the box of a subdomain
        //  (0 inside; the outer boxes reach to infinity)
        scalar distance(const point& x, const label domain) const;

        //- Describe the decomposition (the log)
        void writeInfo(Ostream& os) const;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
