/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::freeSurfaceModel

Description
    Run-time selectable free-surface recognition. Selected by the 'type'
    entry of the freeSurface sub-dictionary of constant/cpmProperties:

    \verbatim
    freeSurface
    {
        type    spoke;      // paper Section 2.3
        ...                 // model coefficients
    }
    \endverbatim

    detect() flags every fluid particle that lies on the free surface.
    Wall particles are never flagged; a fluid particle against a wall is
    not on the free surface because of the wall. Given the tank's walls
    (tankSolid), a model can tell the wall behind a face from the dry,
    empty part of the tank above the liquid, where a wall particle's
    neighbourhood also reaches (see spoke, 'wallCover').

SourceFiles
    freeSurfaceModel.C
    freeSurfaceModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_freeSurfaceModel_H
#define cpm_freeSurfaceModel_H

#include "cpmTypes.H"
#include "neighbourList.H"
#include "vectorField.H"
#include "labelList.H"
#include "boolList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

class tankSolid;

/*---------------------------------------------------------------------------*\
                        Class freeSurfaceModel Declaration
\*---------------------------------------------------------------------------*/

class freeSurfaceModel
{
protected:

    // Protected Data

        const spaceInfo& space_;

        dictionary coeffs_;

        //- Share of the full lattice's neighbour count below which a fluid
        //  particle is free surface whatever the model says
        scalar minNeighbourFraction_;


public:

    //- Runtime type information
    TypeName("freeSurfaceModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            freeSurfaceModel,
            dictionary,
            (
                const dictionary& dict,
                const spaceInfo& space
            ),
            (dict, space)
        );


    // Constructors

        freeSurfaceModel(const dictionary& dict, const spaceInfo& space);


    // Selectors

        //- Select from dict's 'type' entry (dict is the freeSurface
        //  sub-dictionary); an unknown type lists the valid ones
        static autoPtr<freeSurfaceModel> New
        (
            const dictionary& dict,
            const spaceInfo& space
        );


    //- Destructor
    virtual ~freeSurfaceModel() = default;


    // Member Functions

        //- Flag the free-surface particles. kind[i] is FLUID or WALL;
        //  isFree is resized to x.size(); wall particles get false.
        //  nbr is the solver's neighbour list (radius r_e = 2.1 L0 by
        //  default): models use the neighbours it holds and no others.
        //  walls, if given, are the tank's walls at x's time.
        virtual void detect
        (
            const vectorField& x,
            const UList<label>& kind,
            const neighbourList& nbr,
            boolList& isFree,
            const tankSolid* walls = nullptr
        ) const = 0;

        //- Also flag the fluid particles with fewer neighbours than
        //  minNeighbourFraction x nLattice (the full lattice's count within
        //  r_e): a few particles of a splash that cover each other's spokes
        //  are no interior; their Laplacian rows are near-singular
        void markSparse
        (
            const UList<label>& kind,
            const neighbourList& nbr,
            const label nLattice,
            boolList& isFree
        ) const;

        //- One line for the log: the model and its parameters
        virtual void writeInfo(Ostream& os) const = 0;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
