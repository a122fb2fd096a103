// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "wallBoundary.H"
#include "dictionaryCheck.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::wallBoundary> Foam::SPH::wallBoundary::New
(
    const dictionary& dict
)
{
    const word modelType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "wallBoundary",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<wallBoundary> model(cstrIter()(dict));
    dictionaryCheck::allowOnly(dict, model->entries());
    return model;
}
