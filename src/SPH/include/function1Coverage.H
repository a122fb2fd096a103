/*---------------------------------------------------------------------------*\
Function
    Foam::SPH::checkCoverage

Description
    A FatalIOError if the Function1 f of time is a table (table, tableFile,
    csvFile) that does not cover the run [t0, t1]: past its ends OpenFOAM's
    tables hold their end values by default (outOfBounds clamp), so a motion
    or an inflow would silently stop changing.  A table with outOfBounds
    repeat (periodic) passes.  owner names what the entry belongs to in the
    message ("the moving wall 'piston'").

SourceFiles
    (header only)

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_function1Coverage_H
#define SPH_function1Coverage_H

#include "Function1.H"
#include "TableBase.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<class Type>
void checkCoverage
(
    const Function1<Type>& f,
    const dictionary& dict,
    const string& owner,
    const scalar t0,
    const scalar t1
)
{
    const auto* table = dynamic_cast<const Function1Types::TableBase<Type>*>(&f);
    if (!table) return;

    // The coefficients: 'name { type table; ... }' or 'nameCoeffs'
    const entry* ep = dict.findEntry(f.name(), keyType::LITERAL);
    const dictionary* coeffs =
        (ep && ep->isDict()) ? &ep->dict() : dict.findDict(f.name() + "Coeffs");
    if (coeffs && coeffs->getOrDefault<word>("outOfBounds", "clamp") == "repeat")
    {
        return;
    }

    const scalarField x(table->x());
    if (x.empty()) return;
    const scalar tol = 1e-9*max(mag(t1 - t0), VSMALL);
    if (t0 < x.first() - tol || t1 > x.last() + tol)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << f.name() << "' of " << owner.c_str()
            << ": its table covers t = " << x.first() << " to " << x.last()
            << ", but the run goes from " << t0 << " to " << t1
            << " (endTime): past its ends it would hold its end value.  Extend"
            << " the table, or set outOfBounds repeat for a periodic one"
            << exit(FatalIOError);
    }
}

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
