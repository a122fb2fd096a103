// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "particleShifting.H"
#include "dictionaryCheck.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::particleShifting> Foam::SPH::particleShifting::New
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
            "particleShifting",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<particleShifting> model(cstrIter()(dict));
    dictionaryCheck::allowOnly(dict, model->entries());
    return model;
}
