// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "densityDiffusion.H"
#include "dictionaryCheck.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::densityDiffusion> Foam::SPH::densityDiffusion::New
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
            "densityDiffusion",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<densityDiffusion> model(cstrIter()(dict));
    dictionaryCheck::allowOnly(dict, model->entries());
    return model;
}
