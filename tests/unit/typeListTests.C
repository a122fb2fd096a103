/*---------------------------------------------------------------------------*\
Description
    The guard that no selectable model is missing from the type list the
    pair loops are instantiated for (typeList.H): every entry of each
    run-time selection table, constructed with a minimal dictionary, is in
    its list (inTypeList), and every type of the list is in the table:
        viscosityModel    -> viscosityTypes
        densityDiffusion  -> densityDiffusionTypes
        particleShifting  -> particleShiftingTypes
        wallBoundary      -> wallBoundaryTypes
        kernel (2D, 3D)   -> kernelTypes
    and inTypeList is false for a model left out of a list (so that the
    check can fail).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "pairTermTestHelpers.H"
#include "kernelDispatch.H"
#include <set>

using namespace sphTest;

namespace
{

std::string join(const wordList& names)
{
    std::string s;
    for (const word& n : names) s += (s.empty() ? "" : " ") + std::string(n);
    return "(" + s + ")";
}


//- Every table entry is in List and every List type in the table;
//  construct(name) builds the model of that name
template<class List, class Table, class Construct>
void checkTable
(
    const char* family,
    const Table& table,
    const Construct& construct
)
{
    const wordList names(table.sortedToc());
    EXPECT_GE(label(names.size()), label(List::size)) << family;
    for (const word& name : names)
    {
        const auto model = construct(name);
        EXPECT_TRUE(inTypeList<List>(*model))
            << family << " '" << name << "' is selectable but not in its type"
            << " list " << join(List::names());
    }
    for (const word& name : List::names())
    {
        EXPECT_TRUE(table.found(name))
            << family << " type list entry '" << name << "' is not selectable";
    }
}


dictionary modelDict(const word& type, const std::string& entries)
{
    IStringStream is("type " + type + "; " + entries);
    return dictionary(is);
}

} // End anonymous namespace


TEST(typeLists, viscosity)
{
    std::vector<dictionary> keep;
    keep.reserve(64);
    checkTable<viscosityTypes>
    (
        "viscosityModel", *viscosityModel::dictionaryConstructorTablePtr_,
        [&](const word& name)
        {
            keep.push_back(modelDict(name, "alpha 0.02; nu 1e-6;"));
            return viscosityModel::dictionaryConstructorTablePtr_->cfind(name)()(keep.back());
        }
    );
}


TEST(typeLists, densityDiffusion)
{
    std::vector<dictionary> keep;
    keep.reserve(64);
    checkTable<densityDiffusionTypes>
    (
        "densityDiffusion", *densityDiffusion::dictionaryConstructorTablePtr_,
        [&](const word& name)
        {
            keep.push_back(modelDict(name, "delta 0.1;"));
            return densityDiffusion::dictionaryConstructorTablePtr_->cfind(name)()(keep.back());
        }
    );
}


TEST(typeLists, particleShifting)
{
    std::vector<dictionary> keep;
    keep.reserve(64);
    checkTable<particleShiftingTypes>
    (
        "particleShifting", *particleShifting::dictionaryConstructorTablePtr_,
        [&](const word& name)
        {
            keep.push_back(modelDict(name, ""));
            return particleShifting::dictionaryConstructorTablePtr_->cfind(name)()(keep.back());
        }
    );
}


TEST(typeLists, wallBoundary)
{
    std::vector<dictionary> keep;
    keep.reserve(64);
    checkTable<wallBoundaryTypes>
    (
        "wallBoundary", *wallBoundary::dictionaryConstructorTablePtr_,
        [&](const word& name)
        {
            keep.push_back(modelDict(name, ""));
            return wallBoundary::dictionaryConstructorTablePtr_->cfind(name)()(keep.back());
        }
    );
}


TEST(typeLists, kernel)
{
    std::vector<dictionary> keep;
    keep.reserve(64);
    for (const label dim : {2, 3})
    {
        checkTable<kernelTypes>
        (
            "kernel", *kernel::dictionaryConstructorTablePtr_,
            [&](const word& name)
            {
                keep.push_back(modelDict(name, "hdx 1.3;"));
                return kernel::dictionaryConstructorTablePtr_->cfind(name)()(keep.back(), dim);
            }
        );
    }
}


TEST(typeLists, missingTypeIsDetected)
{
    const dictionary d(modelDict("laminar", "nu 1e-6;"));
    const viscosityModels::laminarViscosity model(d);
    const viscosityModel& laminar = model;
    EXPECT_TRUE(inTypeList<viscosityTypes>(laminar));
    EXPECT_FALSE
    (
        (inTypeList<typeList<viscosityModels::noViscosity, viscosityModels::artificialViscosity>>(laminar))
    ) << "inTypeList of a model left out of the list";
}


// ************************************************************************* //
