// Bad contact input is a koppla::Error naming the contact and the field; unsupported options
// are warnings, never silent.
#include "TestMesh.hpp"
#include "core/Error.hpp"
#include "fe/contact/ContactSet.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

using namespace koppla::fe;
using namespace koppla::fe::contact::testing;

namespace {

TestMesh twoBlocks() {
    TestMesh m;
    m.addBlock({0, 0, 0}, {1, 1, 1}, {1, 1, 1}, 2, 1e9, 8000);
    m.addBlock({0, 0, 1.1}, {1, 1, 1}, {1, 1, 1}, 1, 1e9, 8000);
    m.addContact(Contact::Kind::AutomaticSurfaceToSurface, partSurface(1), partSurface(2));
    m.model.contacts[0].id = 7;
    return m;
}

void expectError(const std::function<void(TestMesh&)>& edit, const std::string& fragment) {
    TestMesh m = twoBlocks();
    edit(m);
    try {
        ContactSet set(m.model, m.view(), 0.1);
        FAIL() << "no error, expected: " << fragment;
    } catch (const koppla::Error& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

} // namespace

TEST(ContactErrors, MissingPart) {
    expectError([](TestMesh& m) { m.model.contacts[0].b.id = 9; },
                "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE id 7: SURFB part 9 has no solid elements");
}

TEST(ContactErrors, MissingSegmentSet) {
    expectError(
        [](TestMesh& m) {
            m.model.contacts[0].a = {ContactSurface::Type::SegmentSet, 4};
        },
        "id 7: SURFA segment set 4 does not exist");
}

TEST(ContactErrors, SegmentWithUnknownNode) {
    expectError(
        [](TestMesh& m) {
            m.model.segmentSets.push_back({4, {{1, 2, 3, 99}}, {}});
            m.model.contacts[0].a = {ContactSurface::Type::SegmentSet, 4};
        },
        "id 7: SURFA segment set 4: node 99 does not exist");
}

TEST(ContactErrors, SegmentThatIsNotAFace) {
    expectError(
        [](TestMesh& m) {
            m.model.segmentSets.push_back({4, {{1, 2, 7, 8}}, {}}); // a diagonal plane of the cube
            m.model.contacts[0].a = {ContactSurface::Type::SegmentSet, 4};
        },
        "id 7: SURFA segment set 4: segment 1 2 7 8 is not a face of a solid element");
}

TEST(ContactErrors, MissingPartSet) {
    expectError(
        [](TestMesh& m) {
            m.model.contacts[0].b = {ContactSurface::Type::PartSet, 3};
        },
        "id 7: SURFB part set 3 does not exist");
}

TEST(ContactErrors, UnsupportedSurfaceType) {
    expectError(
        [](TestMesh& m) { m.model.contacts[0].b.type = static_cast<ContactSurface::Type>(4); },
        "id 7: SURFB type 4 is not supported");
}

TEST(ContactErrors, NegativeVdc) {
    expectError([](TestMesh& m) { m.model.contacts[0].vdc = -5; }, "id 7: VDC must be in");
}

TEST(ContactErrors, ZeroBulkModulus) {
    expectError([](TestMesh& m) { m.bulk[1] = 0.0; },
                "id 7: SURFA: element 2 needs a positive volume and bulk modulus");
}

TEST(ContactErrors, FrictionAndSoftAreWarnings) {
    TestMesh m = twoBlocks();
    m.model.contacts[0].fs = 0.3;
    m.model.contacts[0].soft = 2;
    std::vector<std::string> logged;
    koppla::Logger logger([&](koppla::LogLevel level, std::string_view s) {
        EXPECT_EQ(level, koppla::LogLevel::Warning);
        logged.emplace_back(s);
    });
    ContactSet set(m.model, m.view(), 0.1, logger);
    ASSERT_EQ(logged.size(), 2u);
    EXPECT_NE(logged[0].find("id 7: friction (FS 0.3, FD 0) is not modelled"), std::string::npos);
    EXPECT_NE(logged[1].find("id 7: SOFT = 2 is not supported"), std::string::npos);
    EXPECT_EQ(set.warnings(), logged);
}

TEST(ContactErrors, PartSetAndSegmentSetSurfacesWork) {
    TestMesh m = twoBlocks();
    m.model.partSets.push_back({3, {1}});
    // B's top face (node ids 5 6 8 7 at (0,0,1) (1,0,1) (1,1,1) (0,1,1)) as a segment set.
    m.model.segmentSets.push_back({4, {{5, 6, 8, 7}}, {}});
    m.model.contacts[0].a = {ContactSurface::Type::PartSet, 3};
    m.model.contacts[0].b = {ContactSurface::Type::SegmentSet, 4};
    ContactSet set(m.model, m.view(), 0.1);
    EXPECT_FALSE(set.empty());
    // The same forces as with the two parts' full surfaces when A (z from 1.1) is pushed 1 mm into
    // B's top face: the segment set holds exactly the face in contact.
    TestMesh parts = twoBlocks();
    ContactSet reference(parts.model, parts.view(), 0.1);
    auto x = m.x;
    for (std::size_t i = 3 * 8; i < x.size(); i += 3) x[i + 2] -= 0.101;
    std::vector<double> v(x.size(), 0.0), f(x.size(), 0.0), g(x.size(), 0.0);
    set.addForces(x, v, f, 1e-6);
    reference.addForces(x, v, g, 1e-6);
    EXPECT_EQ(set.activePairs(), 8u); // A's 4 bottom nodes on B's face, B's 4 top nodes on A's
    EXPECT_EQ(reference.activePairs(), 8u);
    for (std::size_t i = 0; i < f.size(); ++i) EXPECT_DOUBLE_EQ(f[i], g[i]) << i;
}
