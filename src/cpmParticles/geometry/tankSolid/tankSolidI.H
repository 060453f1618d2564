/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

inline Foam::cpm::tankSolid::tankSolid(const tankShape& tank)
:
    tank_(tank),
    T_(septernion::I),
    moved_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline void Foam::cpm::tankSolid::setPose(const septernion& T)
{
    T_ = T;
    moved_ = true;
}


inline bool Foam::cpm::tankSolid::solid(const point& p) const
{
    return !tank_.inside(moved_ ? T_.invTransformPoint(p) : p);
}


// ************************************************************************* //
