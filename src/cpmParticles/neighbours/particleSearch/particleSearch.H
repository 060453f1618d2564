/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::particleSearch

Description
    The particles of a registered cloud binned at their current positions
    in a cellLinkedList of cell size r_e (the solver's search radius, from
    cpmSettings), for point and line queries in O(neighbours): one binning
    per time step, shared by every function object of the step.

    Registered on Time as "<cloud>Search"; New() returns the registered
    one or makes and registers it. update() bins the cloud once per time
    index (again if the cloud or its particle count changed), lazily, at
    the first call of the step. The positions move after the solver's own
    neighbour search (corrector, shifting), so its list is not reused: the
    binning here sees the positions the function objects sample.

    wetWall(i) is the rule of pressureEquation::wetWall (a wall particle
    takes part in the pressure equation, and so carries a wall pressure,
    when a fluid particle is among its neighbours within r_e) evaluated at
    the current positions with the query instead of a neighbour list.

Usage
    Reads no dictionary (the radius and the space are cpmSettings'). In a
    function object's execute():
    \verbatim
        cpm::particleSearch& search = cpm::particleSearch::New(time_);
        if (!search.update()) { ... no cloud ... }
        search.query(x, search.radius(), near);     // near: a member
        for (const label j : near) { ... search.wetWall(j) ... }
    \endverbatim

SourceFiles
    particleSearch.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_particleSearch_H
#define cpm_particleSearch_H

#include "cellLinkedList.H"
#include "cpmSettings.H"
#include "cpmCloudFields.H"
#include "regIOobject.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                       Class particleSearch Declaration
\*---------------------------------------------------------------------------*/

class particleSearch
:
    public regIOobject
{
    // Private Data

        const Time& runTime_;

        const word cloudName_;

        const cpmSettings& settings_;

        cellLinkedList cells_;

        //- What was binned: time index (-1: nothing yet), cloud, particle
        //  count and position storage
        label binnedIndex_;
        const cpmCloudFields* binnedCloud_;
        label binnedSize_;
        const vector* binnedData_;


        //- No copy construct
        particleSearch(const particleSearch&) = delete;

        //- No copy assignment
        void operator=(const particleSearch&) = delete;


public:

    //- Runtime type information
    TypeName("particleSearch");


    // Constructors

        //- Construct for the cloud registered as "<cloudName>Fields" (not
        //  registered: see New)
        particleSearch(const Time& runTime, const word& cloudName);


    // Selectors

        //- The search registered on runTime for cloudName, made and
        //  registered first if there is none yet
        static particleSearch& New
        (
            const Time& runTime,
            const word& cloudName = cpmCloudFields::defaultCloudName
        );


    //- Destructor
    virtual ~particleSearch() = default;


    // Member Functions

        //- Registry name of the search of cloudName
        static word registryName(const word& cloudName)
        {
            return cloudName + "Search";
        }

        const word& cloudName() const { return cloudName_; }

        const cpmSettings& settings() const { return settings_; }

        //- The registered cloud, or nullptr if there is none (yet)
        const cpmCloudFields* findCloud() const;

        //- Bin the cloud's current positions unless done at this time
        //  index; the cloud, or nullptr (nothing binned) without one
        const cpmCloudFields* update();

        //- The binned cloud (update() first)
        const cpmCloudFields& cloud() const { return *binnedCloud_; }

        //- The cell list (update() first)
        const cellLinkedList& cells() const { return cells_; }

        //- Cell size and default query radius: r_e [m]
        scalar radius() const { return settings_.re(); }

        //- The particles within radius of p (in-plane distance in 2D), in
        //  increasing index order, into result (cleared first)
        void query
        (
            const point& p,
            const scalar radius,
            DynamicList<label>& result
        ) const
        {
            cells_.query(p, radius, binnedCloud_->positions(), result);
        }

        //- Whether wall particle i has a fluid particle within r_e: the
        //  rule of pressureEquation::wetWall at the current positions
        bool wetWall(const label i) const;

        //- Visit a superset of the particles within radius of the segment
        //  [a, b] (see cellLinkedList::forEachNearSegment)
        template<class Visit>
        void forEachNearSegment
        (
            const point& a,
            const point& b,
            const scalar radius,
            Visit&& visit
        ) const
        {
            cells_.forEachNearSegment(a, b, radius, visit);
        }

        //- Nothing to write
        virtual bool writeData(Ostream&) const { return true; }
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
