/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::neighbourList

Description
    Neighbours of every particle in compressed-row form: the neighbours of
    particle i are indices()[offsets()[i] .. offsets()[i+1]-1], the particle
    itself excluded. Storage only grows, so that rebuilding it every step
    allocates nothing once the largest size has been seen.

    Every per-pair array of the operators (gradient and Laplacian weights)
    uses the same pair numbering k = offsets()[i] + n.

    Header only: cellLinkedList::build() fills it.

\*---------------------------------------------------------------------------*/

#ifndef cpm_neighbourList_H
#define cpm_neighbourList_H

#include "DynamicList.H"
#include "label.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                        Class neighbourList Declaration
\*---------------------------------------------------------------------------*/

class neighbourList
{
    // Private Data

        //- Start of each particle's neighbours, size nParticles + 1
        DynamicList<label> offsets_;

        //- Neighbour indices of all particles, back to back
        DynamicList<label> indices_;

        //- Search radius the list was built with
        scalar radius_;


public:

    friend class cellLinkedList;

    // Constructors

        neighbourList()
        :
            offsets_(1, label(0)),
            indices_(),
            radius_(0)
        {}


    // Member Functions

        //- Number of particles
        label size() const
        {
            return offsets_.size() - 1;
        }

        //- Number of (directed) pairs
        label nPairs() const
        {
            return offsets_.last();
        }

        scalar radius() const
        {
            return radius_;
        }

        //- First pair of particle i
        label begin(const label i) const
        {
            return offsets_[i];
        }

        //- One past the last pair of particle i
        label end(const label i) const
        {
            return offsets_[i + 1];
        }

        //- Number of neighbours of particle i
        label count(const label i) const
        {
            return offsets_[i + 1] - offsets_[i];
        }

        //- Neighbour of pair k
        label operator[](const label k) const
        {
            return indices_[k];
        }

        const DynamicList<label>& offsets() const
        {
            return offsets_;
        }

        const DynamicList<label>& indices() const
        {
            return indices_;
        }
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
