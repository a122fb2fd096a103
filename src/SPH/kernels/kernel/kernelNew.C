// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "kernel.H"
#include "dictionaryCheck.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::kernel> Foam::SPH::kernel::New
(
    const dictionary& dict,
    const label dim
)
{
    const word modelType(dict.getOrDefault<word>("type", "wendlandC2"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "kernel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<kernel> model(cstrIter()(dict, dim));
    dictionaryCheck::allowOnly(dict, model->entries());

    // Below a support of 2.4 dx the kernel sum of a lattice is far from one
    // and the pair loop may see no neighbour at all (hdx 0.5: a division
    // by a zero density sum)
    const scalar minSupport = 2.4;
    const scalar minHdx = minSupport/model->qMax();
    if (model->hdx() < minHdx*(1 - 1e-12))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'hdx' " << model->hdx() << " is below the stable range"
            << " of kernel " << modelType << ": its support is "
            << model->qMax() << " h, and it needs a support of at least "
            << minSupport << " dx, i.e. hdx >= " << minHdx
            << " (typical: " << 2.6/model->qMax() << " to " << 4.0/model->qMax() << ")"
            << exit(FatalIOError);
    }
    return model;
}
