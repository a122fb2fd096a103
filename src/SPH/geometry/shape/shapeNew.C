// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "shape.H"
#include "setupChecks.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::shape> Foam::SPH::shape::New
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const fileName& caseDir
)
{
    const word shapeType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(shapeType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "shape",
            shapeType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<shape>(cstrIter()(name, dict, dim, caseDir));
}


Foam::PtrList<Foam::SPH::shape> Foam::SPH::shape::NewList
(
    const word& parentName,
    const dictionary& dict,
    const label dim,
    const fileName& caseDir
)
{
    // A word or a value among the shapes is refused, not skipped
    setupChecks::allSubDicts(dict, "shape");
    PtrList<shape> shapes;
    for (const entry& e : dict)
    {
        shapes.append
        (
            New(parentName + "." + e.keyword(), e.dict(), dim, caseDir).ptr()
        );
    }
    if (shapes.empty())
    {
        FatalIOErrorInFunction(dict)
            << "No shape sub-dictionaries in " << dict.dictName()
            << exit(FatalIOError);
    }
    return shapes;
}


// ************************************************************************* //
