/*---------------------------------------------------------------------------*\
Application
    sphGeometryTests

Description
    GoogleTest unit tests of the shapes of libSPH (src/SPH/geometry), the
    geometry of sphPacking:
      - box (sharp and round corners), cylinder (2D circle, 3D capped),
        sphere: inside tests and signed distances at points with known
        answers, outward normals;
      - for random points: inside() agrees with the sign of the distance,
        and p - d n lands on the surface (d the distance, n the normal);
      - union and difference: inside and the min/max distance rules;
      - triSurface: a closed cube STL agrees with the box (inside, distance,
        normal), a cube with inward normals is flipped and agrees too, an
        open cube and a missing file are FatalIOErrors naming the file;
      - an unknown shape type is a FatalIOError listing the valid types.

    FatalError and FatalIOError throw here (see main), so the tests catch
    them.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "shape.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "error.H"
#include "OSspecific.H"
#include <gtest/gtest.h>
#include <fstream>
#include <random>
#include <unistd.h>

using namespace Foam;
using namespace Foam::SPH;

namespace
{

autoPtr<shape> make(const std::string& text, const label dim)
{
    IStringStream is(text);
    dictionary dict(is);
    return shape::New("test", dict, dim, fileName("/nonexistent"));
}

//- A point as text for the failure messages
std::string str(const point& p)
{
    OStringStream os;
    os << p;
    return os.str();
}

std::string errorText(const IOerror& e)
{
    OStringStream os;
    e.write(os);
    return os.str();
}

//- Temporary directory holding <dir>/constant/triSurface
class tempCase
{
    fileName dir_;

public:

    tempCase()
    {
        char buf[] = "/tmp/sphGeometryTests_XXXXXX";
        dir_ = mkdtemp(buf);
        mkDir(dir_/"constant"/"triSurface");
    }

    ~tempCase() { rmDir(dir_); }

    const fileName& dir() const { return dir_; }

    //- Write an ASCII STL of the unit cube [0,1]^3 (outward normals unless
    //  inward, one triangle left out if open)
    fileName cube(const word& name, const bool inward, const bool open) const
    {
        const double v[8][3] =
        {
            {0,0,0},{1,0,0},{1,1,0},{0,1,0},{0,0,1},{1,0,1},{1,1,1},{0,1,1}
        };
        // Outward triangles (counter-clockwise seen from outside)
        const int t[12][3] =
        {
            {0,2,1},{0,3,2}, {4,5,6},{4,6,7}, {0,1,5},{0,5,4},
            {2,3,7},{2,7,6}, {1,2,6},{1,6,5}, {0,4,7},{0,7,3}
        };
        const fileName f(dir_/"constant"/"triSurface"/name);
        std::ofstream os(f);
        os << "solid cube\n";
        for (int k = open ? 1 : 0; k < 12; ++k)
        {
            int a = t[k][0], b = t[k][1], c = t[k][2];
            if (inward) std::swap(b, c);
            os << " facet normal 0 0 0\n  outer loop\n";
            for (const int p : {a, b, c})
            {
                os << "   vertex " << v[p][0] << ' ' << v[p][1] << ' '
                   << v[p][2] << '\n';
            }
            os << "  endloop\n endfacet\n";
        }
        os << "endsolid cube\n";
        return f;
    }
};

//- For random points in a box: inside() == (d < 0), and the point moved by
//  -d along n lies on the surface (for the points inside only, unless the
//  distance outside is exact too)
void checkConsistent
(
    const shape& s,
    const point& lo,
    const point& hi,
    const label dim,
    const scalar tol,
    const bool exactOutside = true
)
{
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(0, 1);
    label nIn = 0;
    for (int k = 0; k < 2000; ++k)
    {
        point p(lo);
        for (label d = 0; d < dim; ++d) p[d] = lo[d] + u(gen)*(hi[d] - lo[d]);
        vector n;
        const scalar d = s.distance(p, n);
        EXPECT_EQ(s.inside(p), d < 0) << "at " << str(p) << ", d = " << d;
        EXPECT_NEAR(mag(n), 1, 1e-12);
        const point q = p - d*n;
        if (d < 0 || exactOutside)
        {
            EXPECT_NEAR(s.distance(q), 0, tol) << "from " << str(p);
        }
        nIn += (d < 0);
    }
    // Both sides were sampled
    EXPECT_GT(nIn, 100);
    EXPECT_LT(nIn, 1900);
}

} // End anonymous namespace


TEST(shapes, boxSharpAndRound)
{
    autoPtr<shape> b = make("type box; min (0 0 0); max (2 1 1);", 3);
    vector n;
    EXPECT_NEAR(b->distance(point(1, 0.5, 0.5), n), -0.5, 1e-14);
    EXPECT_TRUE(b->inside(point(1.9, 0.1, 0.9)));
    EXPECT_FALSE(b->inside(point(2.1, 0.5, 0.5)));
    EXPECT_NEAR(b->distance(point(1.9, 0.5, 0.5), n), -0.1, 1e-14);
    EXPECT_NEAR(n.x(), 1, 1e-14);
    EXPECT_NEAR(b->distance(point(2.3, 0.5, 0.5), n), 0.3, 1e-14);
    // Outside a corner: sharp gives the largest face distance
    EXPECT_NEAR(b->distance(point(2.3, 1.4, 0.5), n), 0.4, 1e-14);
    EXPECT_NEAR(n.y(), 1, 1e-14);

    autoPtr<shape> r =
        make("type box; min (0 0 0); max (2 1 1); corners round;", 3);
    EXPECT_NEAR(r->distance(point(2.3, 1.4, 0.5), n), 0.5, 1e-14);
    EXPECT_NEAR(n.x(), 0.6, 1e-14);
    EXPECT_NEAR(n.y(), 0.8, 1e-14);

    // 2D: z is ignored
    autoPtr<shape> b2 = make("type box; min (0 0 0); max (1 1 0);", 2);
    EXPECT_TRUE(b2->inside(point(0.5, 0.5, 7)));
    EXPECT_NEAR(b2->distance(point(0.5, 0.9, 0)), -0.1, 1e-14);

    checkConsistent(r(), point(-1, -1, -1), point(3, 2, 2), 3, 1e-12);
    checkConsistent(b2(), point(-1, -1, 0), point(2, 2, 0), 2, 1e-12, false);

    // max not above min
    EXPECT_THROW(make("type box; min (0 0 0); max (1 0 1);", 3), IOerror);
}


TEST(shapes, cylinder)
{
    autoPtr<shape> c2 =
        make("type cylinder; centre (1 1 0); radius 0.5;", 2);
    vector n;
    EXPECT_NEAR(c2->distance(point(1, 1, 0)), -0.5, 1e-14);
    EXPECT_NEAR(c2->distance(point(1.3, 1.4, 3), n), 0, 1e-14);
    EXPECT_NEAR(c2->distance(point(1, 2, 0), n), 0.5, 1e-14);
    EXPECT_NEAR(n.y(), 1, 1e-14);
    checkConsistent(c2(), point(0, 0, 0), point(2, 2, 0), 2, 1e-12);

    autoPtr<shape> c3 = make
    (
        "type cylinder; point1 (0 0 0); point2 (0 0 2); radius 0.5;", 3
    );
    EXPECT_NEAR(c3->distance(point(0, 0, 1)), -0.5, 1e-14);
    EXPECT_NEAR(c3->distance(point(0, 0.1, 1.9), n), -0.1, 1e-14);
    EXPECT_NEAR(n.z(), 1, 1e-14);
    EXPECT_NEAR(c3->distance(point(0, 0, 2.5), n), 0.5, 1e-14);
    // Beyond the rim: Euclidean distance to the rim circle
    EXPECT_NEAR(c3->distance(point(0.8, 0, 2.4), n), 0.5, 1e-14);
    EXPECT_NEAR(n.x(), 0.6, 1e-14);
    EXPECT_FALSE(c3->inside(point(0, 0, -0.01)));
    checkConsistent(c3(), point(-1, -1, -1), point(1, 1, 3), 3, 1e-12);

    EXPECT_THROW(make("type cylinder; centre (0 0 0); radius 0;", 2), IOerror);
}


TEST(shapes, sphere)
{
    autoPtr<shape> s = make("type sphere; centre (1 2 3); radius 0.5;", 3);
    vector n;
    EXPECT_NEAR(s->distance(point(1, 2, 3)), -0.5, 1e-14);
    EXPECT_NEAR(s->distance(point(1, 2, 4), n), 0.5, 1e-14);
    EXPECT_NEAR(n.z(), 1, 1e-14);
    EXPECT_TRUE(s->inside(point(1.2, 2.2, 3.2)));
    EXPECT_FALSE(s->inside(point(1.3, 2.3, 3.3)));
    checkConsistent(s(), point(0, 1, 2), point(2, 3, 4), 3, 1e-12);

    // 2D: a circle in the x-y plane
    autoPtr<shape> s2 = make("type sphere; centre (1 2 3); radius 0.5;", 2);
    EXPECT_NEAR(s2->distance(point(1, 2.25, -5)), -0.25, 1e-14);
}


TEST(shapes, unionAndDifference)
{
    autoPtr<shape> u = make
    (
        "type union; shapes {"
        "  a { type sphere; centre (0 0 0); radius 1; }"
        "  b { type box; min (0.5 -0.2 -0.2); max (3 0.2 0.2); } }",
        3
    );
    EXPECT_TRUE(u->inside(point(-0.5, 0, 0)));
    EXPECT_TRUE(u->inside(point(2.5, 0, 0)));
    EXPECT_FALSE(u->inside(point(2.5, 0.5, 0)));
    EXPECT_NEAR(u->distance(point(0, 0, 0)), -1, 1e-14);
    EXPECT_NEAR(u->distance(point(2.5, 0.5, 0)), 0.3, 1e-14);

    autoPtr<shape> d = make
    (
        "type difference;"
        " from { type box; min (0 0 0); max (1 1 0); }"
        " subtract { hole { type cylinder; centre (0.5 0.5 0); radius 0.2; } }",
        2
    );
    vector n;
    EXPECT_FALSE(d->inside(point(0.5, 0.5, 0)));
    EXPECT_TRUE(d->inside(point(0.1, 0.1, 0)));
    // Near the hole: distance to the hole, normal into the hole
    EXPECT_NEAR(d->distance(point(0.5, 0.75, 0), n), -0.05, 1e-14);
    EXPECT_NEAR(n.y(), -1, 1e-14);
    // Inside the hole: positive
    EXPECT_NEAR(d->distance(point(0.5, 0.6, 0)), 0.1, 1e-14);
    // Near the box face
    EXPECT_NEAR(d->distance(point(0.95, 0.5, 0), n), -0.05, 1e-14);
    EXPECT_NEAR(n.x(), 1, 1e-14);
    checkConsistent(d(), point(-0.5, -0.5, 0), point(1.5, 1.5, 0), 2, 1e-12, false);
}


TEST(shapes, triSurfaceCube)
{
    tempCase tc;
    tc.cube("cube.stl", false, false);
    tc.cube("inward.stl", true, false);
    IStringStream is("type triSurface; file \"cube.stl\";");
    dictionary dict(is);
    autoPtr<shape> cube = shape::New("cube", dict, 3, tc.dir());
    IStringStream is2("type triSurface; file \"inward.stl\";");
    dictionary dict2(is2);
    autoPtr<shape> inward = shape::New("inward", dict2, 3, tc.dir());
    autoPtr<shape> box =
        make("type box; min (0 0 0); max (1 1 1); corners round;", 3);

    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-0.5, 1.5);
    for (int k = 0; k < 1000; ++k)
    {
        const point p(u(gen), u(gen), u(gen));
        vector n1, n2, n3;
        const scalar d1 = cube->distance(p, n1);
        const scalar d2 = inward->distance(p, n2);
        const scalar d3 = box->distance(p, n3);
        EXPECT_EQ(cube->inside(p), box->inside(p)) << str(p);
        EXPECT_EQ(inward->inside(p), box->inside(p)) << str(p);
        EXPECT_NEAR(d1, d3, 1e-10) << str(p);
        EXPECT_NEAR(d2, d3, 1e-10) << str(p);
        if (mag(d3) > 1e-6)
        {
            EXPECT_NEAR(mag(n1 - n3), 0, 1e-8) << str(p);
        }
    }
}


TEST(shapes, triSurfaceErrors)
{
    tempCase tc;
    tc.cube("open.stl", false, true);
    IStringStream is("type triSurface; file \"open.stl\";");
    dictionary dict(is);
    try
    {
        shape::New("body", dict, 3, tc.dir());
        FAIL() << "an open surface was accepted";
    }
    catch (const IOerror& e)
    {
        const std::string msg = errorText(e);
        EXPECT_NE(msg.find("not a closed"), std::string::npos) << msg;
        EXPECT_NE(msg.find("open.stl"), std::string::npos) << msg;
        EXPECT_NE(msg.find("3 are open"), std::string::npos) << msg;
    }

    IStringStream is2("type triSurface; file \"missing.stl\";");
    dictionary dict2(is2);
    try
    {
        shape::New("body", dict2, 3, tc.dir());
        FAIL() << "a missing file was accepted";
    }
    catch (const IOerror& e)
    {
        const std::string msg = errorText(e);
        EXPECT_NE(msg.find("missing.stl"), std::string::npos) << msg;
        EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
    }
}


TEST(shapes, unknownType)
{
    try
    {
        make("type cone; radius 1;", 3);
        FAIL() << "an unknown shape type was accepted";
    }
    catch (const IOerror& e)
    {
        const std::string msg = errorText(e);
        EXPECT_NE(msg.find("cone"), std::string::npos) << msg;
        for (const char* t : {"box", "cylinder", "sphere", "triSurface", "union", "difference"})
        {
            EXPECT_NE(msg.find(t), std::string::npos) << t << " in " << msg;
        }
    }
}


int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    FatalError.throwExceptions();
    FatalIOError.throwExceptions();
    return RUN_ALL_TESTS();
}


// ************************************************************************* //
