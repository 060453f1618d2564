/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cellLinkedList

Description
    O(N) neighbour search with a cell-linked list: particles are binned
    (counting sort) into cubic cells of the search radius over the bounding
    box of the particles; the neighbours of a particle are then found among
    the 27 (3D) or 9 (2D) surrounding cells. Both passes (count, fill) are
    OpenMP-parallel over particles; the lists are rebuilt every step.

    A bounding box that would need far more cells than there are particles
    means that some particle has flown far away from the others: build()
    then returns the index of the particle farthest from the centroid
    instead of searching, so that the caller can report it.

SourceFiles
    cellLinkedList.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cellLinkedList_H
#define cpm_cellLinkedList_H

#include "neighbourList.H"
#include "cpmTypes.H"
#include "vectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                        Class cellLinkedList Declaration
\*---------------------------------------------------------------------------*/

class cellLinkedList
{
    // Private Data

        const spaceInfo& space_;

        //- Cell of each particle
        DynamicList<label> cellOf_;

        //- Start of each cell in sorted_, size nCells + 1
        DynamicList<label> cellStart_;

        //- Particle indices sorted by cell
        DynamicList<label> sorted_;

        //- Per-cell fill cursor
        DynamicList<label> cursor_;


public:

    // Constructors

        explicit cellLinkedList(const spaceInfo& space)
        :
            space_(space)
        {}


    // Member Functions

        //- Build the neighbours (distance < radius, self excluded) of every
        //  point into nbr. Returns -1 on success, otherwise the index of a
        //  particle that lies absurdly far from the others (nothing built).
        label build
        (
            const vectorField& x,
            const scalar radius,
            neighbourList& nbr
        );
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
