// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
// Case dictionaries of sphPacking: constant/sphProperties (dimension, dx,
// kernel, fluid equation of state, cloudName), constant/g (optional) and
// the packing dictionary (system/sphPackingDict or -dict), read with the
// floating-point trap paused (fpePause, made before createTime.H: a literal
// such as 1e999 is then a bad token, a FatalIOError naming the entry,
// instead of a SIGFPE inside OpenFOAM's number reader)

IOdictionary sphProperties
(
    IOobject
    (
        "sphProperties",
        runTime.constant(),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);

const fileName dictPath
(
    args.getOrDefault<fileName>("dict", runTime.system()/"sphPackingDict")
);
IOdictionary packingDict
(
    IOobject
    (
        dictPath.name(),
        dictPath.path().isAbsolute()
      ? dictPath.path()
      : fileName(runTime.path()/dictPath.path()),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);

// Nothing silently ignored: the entries of the packing dictionary (those
// of the regions and the packing controls are checked by particlePacking)
SPH::setupChecks::checkEntries
(
    packingDict,
    {
        "origin", "regions", "packing", "hydrostatic", "freeSurface",
        "maxParticles"
    }
);

const label dim = sphProperties.get<label>("dimension");
if (dim != 2 && dim != 3)
{
    FatalIOErrorInFunction(sphProperties)
        << "Entry 'dimension' must be 2 or 3, found " << dim
        << exit(FatalIOError);
}
const scalar dx = SPH::setupChecks::spacing(sphProperties, dim);
const word cloudName
(
    sphProperties.getOrDefault<word>("cloudName", "particles")
);
// A 'kernel' that is not a dictionary (kernel wendlandC2;) is refused,
// not replaced by the default kernel
const dictionary* kernelDict =
    SPH::setupChecks::optionalSubDict(sphProperties, "kernel");
autoPtr<SPH::kernel> kernelPtr
(
    SPH::kernel::New
    (
        kernelDict
      ? *kernelDict
      : dictionary(sphProperties, dictionary(sphProperties.name() + ".kernel")),
        dim
    )
);
autoPtr<SPH::equationOfState> eos
(
    SPH::equationOfState::New
    (
        SPH::setupChecks::subDict
        (
            SPH::setupChecks::subDict(sphProperties, "fluid"),
            "equationOfState"
        )
    )
);

vector g(Zero);
{
    IOobject gIO
    (
        "g", runTime.constant(), runTime,
        IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
    );
    if (gIO.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        gIO.readOpt() = IOobject::MUST_READ;
        g = uniformDimensionedVectorField(gIO).value();
    }
}
fpePause.clear();
