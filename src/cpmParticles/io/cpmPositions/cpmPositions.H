/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cpmPositions

Description
    The particle positions of a CPM cloud as a regIOobject, written in the
    legacy (OpenFOAM v1706) "positions" format of Cloud<passiveParticle>,
    the one ParaView's OpenFOAM reader (5.11) lists as region
    lagrangian/<cloud>:

    \verbatim
        class       Cloud<passiveParticle>;
        object      positions;

        N
        (
        (x y z) -1
        ...
        )
    \endverbatim

    The cell label is always -1: the particles are not located in a mesh.
    In binary each particle is a raw block '(' 3 scalars + 1 label ')', as
    particle::writePosition writes it (the positionsCompat1706 layout up to
    facei, no padding for 32- or 64-bit labels); the header's arch entry
    gives the sizes, and a file with other label/scalar sizes is read back
    element by element.

    Reading accepts the same file in ascii or binary, counted "N ( ... )"
    or uncounted "( ... )" lists, and any header class containing "Cloud";
    extra per-particle entries of the v1706 format (written by a Cloud with
    all fields) are not supported.

    Because the object is normally registered to Time with instance
    runTime.timeName() and AUTO_WRITE, regIOobject::writeObject moves the
    instance to the current time on every write, so runTime.write() puts it
    into <time>/<local>/positions.

SourceFiles
    cpmPositions.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmPositions_H
#define cpm_cpmPositions_H

#include "regIOobject.H"
#include "vectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                        Class cpmPositions Declaration
\*---------------------------------------------------------------------------*/

class cpmPositions
:
    public regIOobject
{
    // Private Data

        vectorField positions_;


    // Private Member Functions

        //- Read the list of "(x y z) celli" entries from is
        void readPositions(Istream& is);

        //- Read one entry "(x y z) celli" (ascii) or one raw block (binary)
        void readOne(Istream& is, vector& x) const;


public:

    //- The header class: the one ParaView and OpenFOAM look for
    TypeName("Cloud<passiveParticle>");


    // Constructors

        //- Construct from IOobject: reads the file if MUST_READ, or if
        //  READ_IF_PRESENT and the file exists; otherwise empty
        explicit cpmPositions(const IOobject& io);

        //- Construct from IOobject and positions (not read)
        cpmPositions(const IOobject& io, const vectorField& positions);


    //- Destructor
    virtual ~cpmPositions() = default;


    // Member Functions

        label size() const
        {
            return positions_.size();
        }

        const vectorField& positions() const
        {
            return positions_;
        }

        vectorField& positions()
        {
            return positions_;
        }

        //- Re-read from file (regIOobject interface)
        virtual bool readData(Istream& is);

        //- Write the list in the stream's format (ascii or binary)
        virtual bool writeData(Ostream& os) const;


    // Member Operators

        void operator=(const vectorField& positions)
        {
            positions_ = positions;
        }
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
