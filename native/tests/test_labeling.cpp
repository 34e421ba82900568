#include <gtest/gtest.h>

#include <cmath>

#include "mesh/adjacency.hpp"
#include "semcollapse/errors.hpp"
#include "labels/final_labels.hpp"

using namespace semcollapse;

namespace {

/// Points given as (face, value) pairs.
struct Votes {
  std::vector<int> face, value;
  void add(int f, int v, int times = 1) {
    for (int i = 0; i < times; ++i) {
      face.push_back(f);
      value.push_back(v);
    }
  }
};

/// The final labels by the paper's rule (one density for the mesh), or another occupancy.
std::vector<int> label(const Mesh& mesh, const Votes& votes, Occupancy occupancy = Occupancy::Paper) {
  LabelingOptions options;
  options.occupancy = occupancy;
  return label_faces(mesh, votes.face, votes.value, options);
}

/// A row of quads between x[i] and x[i + 1], 0 <= y <= 1; quad i holds faces 2i and 2i + 1.
Mesh strip(const std::vector<double>& x) {
  Mesh mesh;
  for (double xi : x) mesh.vertices.insert(mesh.vertices.end(), {Vec3(xi, 0, 0), Vec3(xi, 1, 0)});
  for (int i = 0; i + 1 < static_cast<int>(x.size()); ++i) {
    const int b = 2 * i, t = 2 * i + 1, b1 = 2 * i + 2, t1 = 2 * i + 3;
    mesh.faces.push_back({b, b1, t1});
    mesh.faces.push_back({b, t1, t});
  }
  return mesh;
}

/// A sliver (face 0) with base (0,0)-(1,0) of length 1 and two sides of about 0.5,
/// each side shared with a large triangle: below (face 1), left (face 2), right (face 3).
Mesh sliver_between_three() {
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.01, 0}, {0.5, -2, 0}, {-1, 2, 0}, {2, 2, 0}};
  mesh.faces = {{0, 1, 2}, {0, 3, 1}, {0, 2, 4}, {2, 1, 5}};
  return mesh;
}

}  // namespace

TEST(Labeling, MajorityOfThePoints) {
  const Mesh mesh = strip({0, 1});
  Votes votes;
  votes.add(0, 3, 2);
  votes.add(0, 5);
  votes.add(1, 7, 2);
  votes.add(1, 1000, 3);  // values are arbitrary ints (instance ids too)
  EXPECT_EQ(label(mesh, votes), (std::vector<int>{3, 1000}));
}

TEST(Labeling, MajorityTieGoesToTheSmallestValue) {
  const Mesh mesh = strip({0, 1});
  Votes votes;
  votes.add(0, 5, 2);
  votes.add(0, 3, 2);
  votes.add(1, 9, 3);
  votes.add(1, -4, 3);
  EXPECT_EQ(label(mesh, votes), (std::vector<int>{3, -4}));
}

TEST(Labeling, TooFewPointsIsUnknown) {
  // 60 points on four equal faces: 15 expected on each, 1.5 needed.
  const Mesh mesh = strip({0, 1, 2});
  Votes votes;
  votes.add(0, 2);
  votes.add(1, 2, 2);
  votes.add(2, 4, 57);  // face 3 has none
  EXPECT_EQ(label(mesh, votes), (std::vector<int>{-1, 2, 4, -1}));
  LabelingOptions options;
  options.unknown = 99;
  options.min_occupancy = 0.05;
  EXPECT_EQ(label_faces(mesh, votes.face, votes.value, options), (std::vector<int>{2, 2, 4, 99}));
}

TEST(Labeling, UnlabeledPointsFillTheirFaceButDoNotVote) {
  // 60 points on four equal faces: 15 expected on each.
  const Mesh mesh = strip({0, 1, 2});
  Votes votes;
  votes.add(0, 2);
  votes.add(0, -1, 14);  // occupied by the unlabeled points, labeled by its one labeled point
  votes.add(1, -1, 15);  // only unlabeled points: the label of its one neighbour, face 0
  votes.add(2, 4, 15);
  votes.add(3, 4, 15);
  LabelingOptions options;
  options.occupancy = Occupancy::Paper;
  options.unlabeled_points = true;
  EXPECT_EQ(label_faces(mesh, votes.face, votes.value, options), (std::vector<int>{2, 2, 4, 4}));
  options.unlabeled_points = false;  // -1 is then a value that wins faces 0 and 1
  EXPECT_EQ(label_faces(mesh, votes.face, votes.value, options), (std::vector<int>{-1, -1, 4, 4}));
}

TEST(Labeling, TinyFaceTakesTheNeighbourSharingTheLongestEdge) {
  const Mesh mesh = sliver_between_three();
  Votes votes;
  votes.add(1, 1, 30);
  votes.add(2, 2, 30);
  votes.add(3, 3, 30);
  EXPECT_EQ(label(mesh, votes), (std::vector<int>{1, 1, 2, 3}));

  // Two short sides of one value together outweigh the long base.
  Votes same_sides = votes;
  std::fill(same_sides.value.begin() + 60, same_sides.value.end(), 2);
  EXPECT_EQ(label(mesh, same_sides), (std::vector<int>{2, 1, 2, 2}));
}

TEST(Labeling, TinyFaceWithAPointKeepsItsMajority) {
  const Mesh mesh = sliver_between_three();
  Votes votes;
  votes.add(0, 9);  // 0.2 expected: one point is more than its share
  votes.add(1, 1, 30);
  votes.add(2, 2, 30);
  votes.add(3, 3, 30);
  EXPECT_EQ(label(mesh, votes), (std::vector<int>{9, 1, 2, 3}));
}

TEST(Labeling, FillPropagatesThroughAChainOfTinyFaces) {
  // One unit quad with points, then three quads 0.01 wide: far below one expected point each.
  const Mesh mesh = strip({0, 1, 1.01, 1.02, 1.03});
  Votes votes;
  votes.add(0, 4, 20);
  votes.add(1, 4, 20);
  EXPECT_EQ(label(mesh, votes), std::vector<int>(8, 4));
}

TEST(Labeling, TinyFaceWithoutLabeledNeighbourIsUnknown) {
  // Faces 0-1: a labeled unit quad; face 2: a tiny triangle touching it at a vertex only;
  // faces 3-4: a tiny quad whose only neighbour (faces 5-6) has too few points.
  const Mesh left = strip({0, 1}), tiny_quad = strip({5, 5.01, 6});
  Mesh mesh = left;
  mesh.vertices.insert(mesh.vertices.end(), {Vec3(1.01, 1, 0), Vec3(1.01, 1.01, 0)});
  mesh.faces.push_back({3, 4, 5});
  for (const Face& f : tiny_quad.faces) mesh.faces.push_back({f[0] + 6, f[1] + 6, f[2] + 6});
  mesh.vertices.insert(mesh.vertices.end(), tiny_quad.vertices.begin(), tiny_quad.vertices.end());
  Votes votes;
  votes.add(0, 1, 30);
  votes.add(1, 1, 30);
  votes.add(5, 2);
  EXPECT_EQ(label(mesh, votes), (std::vector<int>{1, 1, -1, -1, -1, -1, -1}));
}

TEST(Labeling, AutoKeepsThePapersRuleOnAUniformCloud) {
  // Ten unit quads, one point of value 3 per unit area but none on face 9.
  const Mesh sparse = strip({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  Votes votes;
  for (int f = 0; f < 20; ++f)
    if (f != 9) votes.add(f, 3);
  // Half a point expected: the paper's rule and Auto fill it from its neighbours.
  EXPECT_EQ(label(sparse, votes, Occupancy::Auto), std::vector<int>(20, 3));
  Votes dense;  // eight points expected on each face, none on face 9: a hole
  for (int f = 0; f < 20; ++f)
    if (f != 9) dense.add(f, 3, 8);
  for (Occupancy occupancy : {Occupancy::Paper, Occupancy::Auto})
    EXPECT_EQ(label(sparse, dense, occupancy)[9], -1) << enum_name(occupancy);
  Votes few;  // two points expected, none on face 9: a uniform cloud, so the paper's rule in both
  for (int f = 0; f < 20; ++f)
    if (f != 9) few.add(f, 3, 2);
  for (Occupancy occupancy : {Occupancy::Paper, Occupancy::Auto})
    EXPECT_EQ(label(sparse, few, occupancy)[9], -1) << enum_name(occupancy);
}

TEST(Labeling, FaceConfidenceIsTheShareOfPointsCarryingTheFacesLabel) {
  // Face 0: three of four points agree; face 1: unknown (-1), whose value no point has;
  // face 2: no point.
  const FaceConfidence support = face_confidence({5, -1, 7}, {0, 0, 0, 0, 1, 1, -1}, {5, 5, 9, 5, 5, 9, 7});
  EXPECT_EQ(support.count, (std::vector<int>{4, 2, 0}));
  EXPECT_FLOAT_EQ(support.share[0], 0.75f);
  EXPECT_EQ(support.share[1], 0.0f);
  EXPECT_TRUE(std::isnan(support.share[2]));
  EXPECT_THROW(face_confidence({5}, {0, 0}, {5}), InputError);
  EXPECT_THROW(face_confidence({5}, {1}, {5}), InputError);
}

TEST(Labeling, RejectsMismatchedInputs) {
  const Mesh mesh = strip({0, 1});
  EXPECT_THROW(label_faces(mesh, {0, 1}, {3}, {}), InputError);
  EXPECT_THROW(label_faces(mesh, {2}, {3}, {}), InputError);
}

TEST(Labeling, EdgeFacesGroupsFacesAroundEachEdge) {
  // Two triangles on a diagonal, a third on the same edge, one repeating a vertex.
  const std::vector<MeshEdge> edges = edge_faces({{0, 1, 2}, {0, 2, 3}, {2, 0, 4}, {1, 1, 3}});
  ASSERT_EQ(edges.size(), 8u);
  EXPECT_EQ(edges[1].vertices, (std::array<int, 2>{0, 2}));
  EXPECT_EQ(edges[1].faces, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(edges[5].vertices, (std::array<int, 2>{1, 3}));
  EXPECT_EQ(edges[5].faces, (std::vector<int>{3}));
}
