#include "shape.H"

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
    const dictionary& dict,
    const label dim,
    const fileName& caseDir
)
{
    PtrList<shape> shapes;
    for (const entry& e : dict)
    {
        if (e.isDict())
        {
            shapes.append(New(e.keyword(), e.dict(), dim, caseDir).ptr());
        }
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
