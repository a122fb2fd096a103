// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "openBoundary.H"
#include "dictionaryCheck.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::openBoundary> Foam::SPH::openBoundary::New
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const scalar dx,
    const scalar support
)
{
    const word modelType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "openBoundary",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<openBoundary> model(cstrIter()(name, dict, dim, dx, support));
    dictionaryCheck::allowOnly(dict, model->entries());
    return model;
}


// ************************************************************************* //
