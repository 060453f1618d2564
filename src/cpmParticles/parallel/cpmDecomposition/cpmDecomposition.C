/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.
\*---------------------------------------------------------------------------*/

#include "cpmDecomposition.H"
#include "labelVector.H"

#include <algorithm>

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

const Foam::Enum<Foam::cpm::cpmDecomposition::methodType>
Foam::cpm::cpmDecomposition::methodNames
({
    { methodType::simple, "simple" },
    { methodType::hierarchical, "hierarchical" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cpm::cpmDecomposition::quantileCuts
(
    List<scalar>& v,
    const label m,
    scalarList& cuts,
    const label offset
)
{
    std::sort(v.begin(), v.end());
    const label N = v.size();
    for (label k = 1; k < m; ++k)
    {
        scalar c = 0;
        if (N > 0)
        {
            // Between two distinct coordinates: a lattice puts whole rows
            // at one coordinate, and a cut through a row would make its
            // owner depend on round-off
            const label idx = max(label(1), min(N - 1, k*N/m));
            const scalar lo = v[idx - 1];
            label j = idx;
            while (j < N && v[j] <= lo) ++j;
            c = (j < N) ? 0.5*(lo + v[j]) : lo + SMALL;
        }
        cuts[offset + k - 1] = c;
    }
}


Foam::label Foam::cpm::cpmDecomposition::slab
(
    const scalar c,
    const scalarList& cuts,
    const label start,
    const label m
)
{
    label s = 0;
    while (s < m - 1 && c >= cuts[start + s]) ++s;
    return s;
}


void Foam::cpm::cpmDecomposition::interval
(
    const scalarList& cuts,
    const label start,
    const label m,
    const label s,
    scalar& lo,
    scalar& hi
)
{
    lo = (s > 0) ? cuts[start + s - 1] : -GREAT;
    hi = (s < m - 1) ? cuts[start + s] : GREAT;
}


Foam::FixedList<Foam::label, 3>
Foam::cpm::cpmDecomposition::slabsOf(const label domain) const
{
    const label n1 = n_[order_[1]];
    const label n2 = n_[order_[2]];
    FixedList<label, 3> s;
    s[2] = domain % n2;
    s[1] = (domain/n2) % n1;
    s[0] = domain/(n1*n2);
    return s;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::cpmDecomposition::cpmDecomposition
(
    const dictionary& dict,
    const spaceInfo& space
)
:
    nDomains_(dict.get<label>("numberOfSubdomains")),
    method_(methodNames.get("method", dict)),
    n_(1, 1, 1),
    order_({0, 1, 2})
{
    if (nDomains_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'numberOfSubdomains' is " << nDomains_
            << ": expected a positive number" << exit(FatalIOError);
    }

    const word coeffsName(methodNames[method_] + "Coeffs");
    const dictionary* cPtr = dict.findDict("coeffs");
    if (!cPtr)
    {
        cPtr = dict.findDict(coeffsName);
    }
    if (!cPtr)
    {
        FatalIOErrorInFunction(dict)
            << "Method " << methodNames[method_] << " needs the sub-dictionary"
            << " 'coeffs' (or '" << coeffsName << "') with the entry"
            << " n (nx ny nz)" << exit(FatalIOError);
    }
    const dictionary& coeffs = *cPtr;

    const labelVector n(coeffs.get<labelVector>("n"));
    for (direction d = 0; d < 3; ++d)
    {
        if (n[d] < 1)
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'n' is " << n << ": expected three positive"
                << " numbers of subdomains (x y z)" << exit(FatalIOError);
        }
        n_[d] = n[d];
    }
    if (n_.x()*n_.y()*n_.z() != nDomains_)
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'n' is " << n << ": its product "
            << n_.x()*n_.y()*n_.z() << " is not numberOfSubdomains "
            << nDomains_ << exit(FatalIOError);
    }
    if (space.twoD() && n_[space.normal] != 1)
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'n' is " << n << ": this 2D case has its normal along "
            << vector::componentNames[space.normal] << ", which has one layer"
            << " of particles; expected 1 subdomain along it"
            << exit(FatalIOError);
    }

    if (method_ == methodType::hierarchical)
    {
        const word order(coeffs.getOrDefault<word>("order", "xyz"));
        const wordList valid({"xyz", "xzy", "yxz", "yzx", "zxy", "zyx"});
        if (!valid.found(order))
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'order' is " << order << ": expected one of "
                << valid << exit(FatalIOError);
        }
        for (direction l = 0; l < 3; ++l)
        {
            order_[l] = direction(order[l] - 'x');
        }
    }

    const label n0 = n_[order_[0]];
    const label n1 = n_[order_[1]];
    const label n2 = n_[order_[2]];
    cuts_[0].setSize(n0 - 1, 0);
    cuts_[1].setSize(n0*(n1 - 1), 0);
    cuts_[2].setSize(n0*n1*(n2 - 1), 0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::cpmDecomposition::cut(const UList<point>& xFluid)
{
    const label n0 = n_[order_[0]];
    const label n1 = n_[order_[1]];
    const label n2 = n_[order_[2]];
    const direction a0 = order_[0];
    const direction a1 = order_[1];
    const direction a2 = order_[2];

    List<scalar> v(xFluid.size());
    forAll(xFluid, i)
    {
        v[i] = xFluid[i][a0];
    }
    quantileCuts(v, n0, cuts_[0], 0);

    if (method_ == methodType::simple)
    {
        // Each axis on its own: the same cuts in every slab
        scalarList c1(max(n1 - 1, label(0)));
        scalarList c2(max(n2 - 1, label(0)));
        forAll(xFluid, i)
        {
            v[i] = xFluid[i][a1];
        }
        quantileCuts(v, n1, c1, 0);
        forAll(xFluid, i)
        {
            v[i] = xFluid[i][a2];
        }
        quantileCuts(v, n2, c2, 0);
        for (label s = 0; s < n0; ++s)
        {
            for (label k = 0; k < n1 - 1; ++k)
            {
                cuts_[1][s*(n1 - 1) + k] = c1[k];
            }
            for (label t = 0; t < n1; ++t)
            {
                for (label k = 0; k < n2 - 1; ++k)
                {
                    cuts_[2][(s*n1 + t)*(n2 - 1) + k] = c2[k];
                }
            }
        }
        return;
    }

    // hierarchical: each slab cut on its own particles
    labelList s0(xFluid.size());
    forAll(xFluid, i)
    {
        s0[i] = slab(xFluid[i][a0], cuts_[0], 0, n0);
    }
    labelList s01(xFluid.size());
    for (label s = 0; s < n0; ++s)
    {
        DynamicList<scalar> w;
        forAll(xFluid, i)
        {
            if (s0[i] == s) w.append(xFluid[i][a1]);
        }
        quantileCuts(w, n1, cuts_[1], s*(n1 - 1));
    }
    forAll(xFluid, i)
    {
        s01[i] =
            s0[i]*n1
          + slab(xFluid[i][a1], cuts_[1], s0[i]*(n1 - 1), n1);
    }
    for (label b = 0; b < n0*n1; ++b)
    {
        DynamicList<scalar> w;
        forAll(xFluid, i)
        {
            if (s01[i] == b) w.append(xFluid[i][a2]);
        }
        quantileCuts(w, n2, cuts_[2], b*(n2 - 1));
    }
}


Foam::label Foam::cpm::cpmDecomposition::owner(const point& x) const
{
    const label n1 = n_[order_[1]];
    const label n2 = n_[order_[2]];
    const label s0 = slab(x[order_[0]], cuts_[0], 0, n_[order_[0]]);
    const label s1 = slab(x[order_[1]], cuts_[1], s0*(n1 - 1), n1);
    const label s2 =
        slab(x[order_[2]], cuts_[2], (s0*n1 + s1)*(n2 - 1), n2);
    return (s0*n1 + s1)*n2 + s2;
}


Foam::scalar Foam::cpm::cpmDecomposition::distance
(
    const point& x,
    const label domain
) const
{
    const label n0 = n_[order_[0]];
    const label n1 = n_[order_[1]];
    const label n2 = n_[order_[2]];
    const FixedList<label, 3> s(slabsOf(domain));

    FixedList<scalar, 3> lo, hi;
    interval(cuts_[0], 0, n0, s[0], lo[0], hi[0]);
    interval(cuts_[1], s[0]*(n1 - 1), n1, s[1], lo[1], hi[1]);
    interval(cuts_[2], (s[0]*n1 + s[1])*(n2 - 1), n2, s[2], lo[2], hi[2]);

    scalar d2 = 0;
    for (direction l = 0; l < 3; ++l)
    {
        const scalar c = x[order_[l]];
        const scalar d = max(max(lo[l] - c, c - hi[l]), scalar(0));
        d2 += d*d;
    }
    return std::sqrt(d2);
}


void Foam::cpm::cpmDecomposition::writeInfo(Ostream& os) const
{
    os  << "    decomposition: " << nDomains_ << " subdomains, method "
        << methodNames[method_] << ", n " << n_;
    if (method_ == methodType::hierarchical)
    {
        os  << ", order " << vector::componentNames[order_[0]]
            << vector::componentNames[order_[1]]
            << vector::componentNames[order_[2]];
    }
    os  << ", cuts in the tank frame " << cuts_[0];
    if (cuts_[1].size()) os << ' ' << cuts_[1];
    if (cuts_[2].size()) os << ' ' << cuts_[2];
    os  << nl;
}


// ************************************************************************* //
