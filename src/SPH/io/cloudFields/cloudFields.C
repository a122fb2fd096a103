// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "cloudFields.H"
#include "cloudIO.H"
#include "IOobjectList.H"
#include "IOField.H"
#include "labelIOField.H"
#include "scalarIOField.H"
#include "vectorIOField.H"
#include "OSspecific.H"
#include <algorithm>
#include <numeric>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

template<class Type>
Foam::Field<Type> subsetOf
(
    const Foam::Field<Type>& f,
    const Foam::labelUList& particles
)
{
    Foam::Field<Type> s(particles.size());
    forAll(particles, i) s[i] = f[particles[i]];
    return s;
}


template<class Type>
void appendTable
(
    Foam::HashTable<Foam::Field<Type>>& to,
    const Foam::HashTable<Foam::Field<Type>>& from,
    const Foam::string& where
)
{
    if (to.size() != from.size())
    {
        FatalErrorInFunction
            << where.c_str() << " has the " << Foam::pTraits<Type>::typeName
            << " fields " << Foam::flatOutput(from.sortedToc())
            << ", the others " << Foam::flatOutput(to.sortedToc())
            << Foam::exit(Foam::FatalError);
    }
    forAllConstIters(from, iter)
    {
        auto it = to.find(iter.key());
        if (!it.found())
        {
            FatalErrorInFunction
                << where.c_str() << " has the field " << iter.key()
                << ", the others do not" << Foam::exit(Foam::FatalError);
        }
        it.val().append(iter.val());
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::cloudFields::cloudFields
(
    const Time& runTime,
    const word& instance,
    const word& cloudName
)
{
    const fileName local(cloudIO::cloudDir(cloudName));
    positions_ = cloudIO::readPositions(runTime.path()/instance/local/"positions");
    const label n = positions_.size();

    IOobjectList objects(runTime, instance, local);
    objects.erase("positions");
    objects.erase("coordinates");
    for (const word& name : objects.sortedNames(labelIOField::typeName))
    {
        labelField f;
        cloudIO::readField(runTime, instance, cloudName, name, f, n, true);
        labels_.set(name, std::move(f));
    }
    for (const word& name : objects.sortedNames(scalarIOField::typeName))
    {
        scalarField f;
        cloudIO::readField(runTime, instance, cloudName, name, f, n, true);
        scalars_.set(name, std::move(f));
    }
    for (const word& name : objects.sortedNames(vectorIOField::typeName))
    {
        vectorField f;
        cloudIO::readField(runTime, instance, cloudName, name, f, n, true);
        vectors_.set(name, std::move(f));
    }
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::word Foam::SPH::cloudFields::selectTime
(
    const instantList& times,
    const argList& args
)
{
    if (!args.found("time"))
    {
        return times.size() ? times.last().name() : word();
    }
    const scalar t = args.get<scalar>("time");
    for (const instant& i : times)
    {
        if (i.equal(t)) return i.name();
    }
    return word();
}


void Foam::SPH::cloudFields::processorTimes
(
    const argList& args,
    PtrList<Time>& times
)
{
    const fileName casePath(args.path());
    labelList numbers;
    for (const fileName& d : readDir(casePath, fileName::DIRECTORY))
    {
        if (!d.startsWith("processor")) continue;
        label k = -1;
        if (!readLabel(d.substr(9), k) || k < 0)
        {
            FatalErrorInFunction
                << "Directory " << casePath/d << " is not processor<N>"
                << exit(FatalError);
        }
        numbers.append(k);
    }
    if (numbers.empty())
    {
        FatalErrorInFunction
            << "Case " << casePath << " has no processor directory"
            << exit(FatalError);
    }
    Foam::sort(numbers);
    forAll(numbers, k)
    {
        if (numbers[k] != k)
        {
            FatalErrorInFunction
                << "processor" << k << " is missing in " << casePath
                << " (found processor" << numbers[k] << "; "
                << numbers.size() << " processor directories)"
                << exit(FatalError);
        }
    }
    times.setSize(numbers.size());
    forAll(times, k)
    {
        times.set
        (
            k,
            new Time
            (
                Time::controlDictName,
                args.rootPath(),
                args.caseName()/("processor" + Foam::name(k))
            )
        );
    }
}


Foam::SPH::cloudFields Foam::SPH::cloudFields::gather
(
    const PtrList<Time>& procTimes,
    const word& timeName,
    const word& cloudName
)
{
    cloudFields all;
    forAll(procTimes, k)
    {
        const fileName procCloud
        (
            procTimes[k].path()/timeName/cloudIO::cloudDir(cloudName)
        );
        if (!isFile(procCloud/"positions"))
        {
            FatalErrorInFunction
                << "processor" << k << " has no cloud " << cloudName
                << " at time " << timeName << " (" << procCloud << ")"
                << exit(FatalError);
        }
        all.append
        (
            cloudFields(procTimes[k], timeName, cloudName),
            "processor" + Foam::name(k) + "/" + timeName
        );
    }

    // In the order of the global ids; an id twice is an error
    const labelField& ids = all.labels("origId");
    labelList order(ids.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort
    (
        order.begin(), order.end(),
        [&](const label a, const label b) { return ids[a] < ids[b]; }
    );
    for (label i = 1; i < order.size(); ++i)
    {
        if (ids[order[i]] == ids[order[i - 1]])
        {
            FatalErrorInFunction
                << "Particle id " << ids[order[i]] << " is in two particles"
                << " of the processor directories at time " << timeName
                << exit(FatalError);
        }
    }
    return all.subset(order);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::cloudFields::names() const
{
    wordList n(labels_.sortedToc());
    n.append(scalars_.sortedToc());
    n.append(vectors_.sortedToc());
    return n;
}


const Foam::labelField& Foam::SPH::cloudFields::labels
(
    const word& name
) const
{
    const auto it = labels_.cfind(name);
    if (!it.found())
    {
        FatalErrorInFunction
            << "The cloud has no label field " << name << " (fields "
            << flatOutput(names()) << ")" << exit(FatalError);
    }
    return it.val();
}


Foam::SPH::cloudFields Foam::SPH::cloudFields::subset
(
    const labelUList& particles
) const
{
    cloudFields s;
    s.positions_ = subsetOf(positions_, particles);
    forAllConstIters(labels_, it) s.labels_.set(it.key(), subsetOf(it.val(), particles));
    forAllConstIters(scalars_, it) s.scalars_.set(it.key(), subsetOf(it.val(), particles));
    forAllConstIters(vectors_, it) s.vectors_.set(it.key(), subsetOf(it.val(), particles));
    return s;
}


void Foam::SPH::cloudFields::append
(
    const cloudFields& c,
    const string& where
)
{
    if (!size() && labels_.empty() && scalars_.empty() && vectors_.empty())
    {
        *this = c;
        return;
    }
    appendTable(labels_, c.labels_, where);
    appendTable(scalars_, c.scalars_, where);
    appendTable(vectors_, c.vectors_, where);
    positions_.append(c.positions_);
}


void Foam::SPH::cloudFields::write
(
    const Time& runTime,
    const fileName& instance,
    const word& timeName,
    const word& cloudName
) const
{
    const fileName dir(runTime.path()/instance/cloudIO::cloudDir(cloudName));
    mkDir(dir);
    cloudIO::writePositions
    (
        dir/"positions", positions_, timeName/cloudIO::cloudDir(cloudName)
    );
    forAllConstIters(labels_, it)
    {
        cloudIO::writeField(runTime, instance, timeName, cloudName, it.key(), it.val());
    }
    forAllConstIters(scalars_, it)
    {
        cloudIO::writeField(runTime, instance, timeName, cloudName, it.key(), it.val());
    }
    forAllConstIters(vectors_, it)
    {
        cloudIO::writeField(runTime, instance, timeName, cloudName, it.key(), it.val());
    }
}


// ************************************************************************* //
