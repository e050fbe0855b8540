// Unit tests of the VTK-free fan emission of the projected-tetrahedra mapper
// (Core/bccFanEmitter.h), built and run without VTK, against the exact
// quantities of Core/bccCellProjection.h:
//  1. OrthographicFanEmitter, every tetrahedron type of the true-BCC, a scaled
//     BCC and the Cartesian layout under random rotations: the fan's layout
//     (1 + outline vertices, triangles (thick, k, k + 1)), its outline vertices
//     (the tetrahedron's own, with their scalar and normal), the thick vertex
//     against the exact ray/tetrahedron intersection (entry depth, chord,
//     scalars and normals at entry and exit), the fan tiling the projected
//     hull, and linear interpolation over the fan reproducing the exact
//     intersection anywhere inside it; types without projected area emit
//     nothing.
//  2. PerspectiveFanEmitter: the thick vertex (entry, chord, scalars and
//     normals at entry and exit) against the intersection of the ray from the
//     eye through it; tetrahedra behind the eye emit nothing;
//     under an orthographic projection matrix it agrees with the
//     orthographic emitter.
//  3. FanStream: chunk capacity (Full), Clear, the fan count.
// Prints the largest deviations.
#include "bccCellProjection.h"
#include "bccCoreTest.h"
#include "bccFanEmitter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace
{
using Vec3 = std::array<double, 3>;
const double Pi = 3.14159265358979323846;

std::mt19937_64 Rng(0xfa115eedu);
double Uniform(double a, double b)
{
  return std::uniform_real_distribution<double>(a, b)(Rng);
}

double Det3(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
    a[2] * (b[0] * c[1] - b[1] * c[0]);
}

/** Barycentric coordinates of p in the tetrahedron v. */
std::array<double, 4> Barycentric(const Vec3 v[4], const Vec3& p)
{
  auto sub = [](const Vec3& a, const Vec3& b) { return Vec3{ a[0] - b[0], a[1] - b[1], a[2] - b[2] }; };
  const double volume = Det3(sub(v[1], v[0]), sub(v[2], v[0]), sub(v[3], v[0]));
  std::array<double, 4> lambda{};
  for (int n = 0; n < 4; ++n)
  {
    Vec3 w[4] = { v[0], v[1], v[2], v[3] };
    w[n] = p;
    lambda[n] = Det3(sub(w[1], w[0]), sub(w[2], w[0]), sub(w[3], w[0])) / volume;
  }
  return lambda;
}

/** The parameter interval [t0, t1] of the ray o + t d inside the tetrahedron
 * (false when it misses), with the barycentrics at both ends. */
bool Intersect(const Vec3 v[4], const Vec3& o, const Vec3& d, double& t0, double& t1,
  std::array<double, 4>& l0, std::array<double, 4>& l1)
{
  const std::array<double, 4> a = Barycentric(v, o);
  const std::array<double, 4> b =
    Barycentric(v, Vec3{ o[0] + d[0], o[1] + d[1], o[2] + d[2] });
  t0 = -1e300;
  t1 = 1e300;
  for (int n = 0; n < 4; ++n)
  {
    const double slope = b[n] - a[n];
    if (std::abs(slope) < 1e-12)
    {
      if (a[n] < -1e-9)
      {
        return false;
      }
      continue;
    }
    const double t = -a[n] / slope;
    if (slope > 0.0)
    {
      t0 = std::max(t0, t);
    }
    else
    {
      t1 = std::min(t1, t);
    }
  }
  if (!(t0 <= t1 + 1e-9))
  {
    return false;
  }
  t1 = std::max(t0, t1);
  for (int n = 0; n < 4; ++n)
  {
    l0[n] = a[n] + t0 * (b[n] - a[n]);
    l1[n] = a[n] + t1 * (b[n] - a[n]);
  }
  return true;
}

/** A random rotation (rows: view x, y, z). */
void RandomRotation(double r[3][3])
{
  const double yaw = Uniform(0, 2 * Pi), pitch = Uniform(-Pi / 2, Pi / 2), roll = Uniform(0, 2 * Pi);
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch),
               cr = std::cos(roll), sr = std::sin(roll);
  const double m[3][3] = { { cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr },
    { sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr }, { -sp, cp * sr, cp * cr } };
  std::copy(&m[0][0], &m[0][0] + 9, &r[0][0]);
}

/** A volume of one complex: sample id = base + vertex number. */
struct OneComplex
{
  bcc::ComplexLayout Layout;
  std::int64_t Delta[11];
  std::vector<float> Values, Normals;
  bcc::FanSource Source;

  explicit OneComplex(const bcc::ComplexLayout& layout)
    : Layout(layout)
    , Values(11)
    , Normals(33)
  {
    for (int v = 0; v < 11; ++v)
    {
      this->Delta[v] = v;
      this->Values[v] = static_cast<float>(Uniform(0.0, 1.0));
      Vec3 n = { Uniform(-1, 1), Uniform(-1, 1), Uniform(-1, 1) };
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int c = 0; c < 3; ++c)
      {
        this->Normals[3 * v + c] = static_cast<float>(n[c] / len);
      }
    }
    this->Source.Layout = &this->Layout;
    this->Source.VertexDelta = this->Delta;
    this->Source.Values = this->Values.data();
    this->Source.Normals = this->Normals.data();
  }
};

/** Eye-space vertices of tetrahedron `type` of the complex at `anchor`. */
void TetrahedronInEye(const OneComplex& volume, const bcc::ViewTable& table,
  const double anchor[3], int type, Vec3 eye[4])
{
  for (int n = 0; n < 4; ++n)
  {
    for (int c = 0; c < 3; ++c)
    {
      eye[n][c] = anchor[c] + table.Vertex[volume.Layout.Tetrahedra[type][n]][c];
    }
  }
}

const float* Vertex(const bcc::FanStream& s, std::size_t i)
{
  return s.GetVertices() + i * bcc::FanStream::VertexFloats(s.GetShading());
}

/** Checks the fan's index layout; returns the outline count (0 when malformed). */
int CheckFanLayout(const bcc::FanStream& s)
{
  const int outline = static_cast<int>(s.GetVertexCount()) - 1;
  CHECK(outline == 3 || outline == 4);
  CHECK(s.GetIndexCount() == 3 * static_cast<std::size_t>(outline));
  if ((outline != 3 && outline != 4) || s.GetIndexCount() != 3 * static_cast<std::size_t>(outline))
  {
    return 0;
  }
  for (int k = 0; k < outline; ++k)
  {
    CHECK(s.GetIndices()[3 * k] == 0);
    CHECK(s.GetIndices()[3 * k + 1] == static_cast<std::uint32_t>(1 + k));
    CHECK(s.GetIndices()[3 * k + 2] == static_cast<std::uint32_t>(1 + (k + 1) % outline));
  }
  return outline;
}

double MaxDeviation = 0.0;
void Near(double a, double b, double tolerance, const char* what, int line)
{
  const double e = std::abs(a - b);
  MaxDeviation = std::max(MaxDeviation, e);
  if (!(e <= tolerance))
  {
    std::printf("%s:%d: %s: %.9g vs %.9g\n", __FILE__, line, what, a, b);
    ++Failures;
  }
}
#define NEAR(a, b, tol, what) Near((a), (b), (tol), (what), __LINE__)

/** The outline vertices are the tetrahedron's own, each once, with its data. */
void CheckOutline(const OneComplex& volume, const bcc::FanStream& s, int type,
  const Vec3 eye[4], int outline, bool shading)
{
  const auto& tet = volume.Layout.Tetrahedra[type];
  std::array<bool, 4> used{};
  for (int k = 0; k < outline; ++k)
  {
    const float* p = Vertex(s, 1 + k);
    int match = -1;
    for (int n = 0; n < 4; ++n)
    {
      if (std::abs(p[0] - eye[n][0]) + std::abs(p[1] - eye[n][1]) + std::abs(p[2] - eye[n][2]) < 1e-4)
      {
        match = n;
      }
    }
    CHECK(match >= 0 && !used[match]);
    if (match < 0 || used[match])
    {
      continue;
    }
    used[match] = true;
    const int id = tet[match];
    CHECK(p[3] == volume.Values[id] && p[4] == volume.Values[id] && p[5] == 0.0f);
    if (shading)
    {
      for (int c = 0; c < 3; ++c)
      {
        CHECK(p[6 + c] == volume.Normals[3 * id + c] && p[9 + c] == volume.Normals[3 * id + c]);
      }
    }
  }
}

/** The fan of tetrahedron `type` of the complex at `anchor`: its layout and
 * outline; its eye-space vertices in `eye`. Returns the outline count (0
 * when malformed). */
int CheckFan(const OneComplex& volume, const bcc::ViewTable& table, const double anchor[3],
  int type, const bcc::FanStream& s, Vec3 eye[4])
{
  const int outline = CheckFanLayout(s);
  TetrahedronInEye(volume, table, anchor, type, eye);
  if (outline)
  {
    CheckOutline(volume, s, type, eye, outline, s.GetShading());
  }
  return outline;
}

/** The thick vertex against the intersection [t0, t1] of its ray. */
void CheckThick(const OneComplex& volume, const bcc::FanStream& s, int type, double t1MinusT0,
  const std::array<double, 4>& front, const std::array<double, 4>& back, bool shading)
{
  const auto& tet = volume.Layout.Tetrahedra[type];
  const float* p = Vertex(s, 0);
  double uf = 0.0, ub = 0.0;
  for (int n = 0; n < 4; ++n)
  {
    uf += front[n] * volume.Values[tet[n]];
    ub += back[n] * volume.Values[tet[n]];
  }
  NEAR(p[3], uf, 1e-4, "scalar at entry");
  NEAR(p[5], t1MinusT0, 1e-4, "chord");
  NEAR(p[4], ub, 1e-4, "scalar at exit");
  if (shading)
  {
    for (int c = 0; c < 3; ++c)
    {
      double nf = 0.0, nb = 0.0;
      for (int n = 0; n < 4; ++n)
      {
        nf += front[n] * volume.Normals[3 * tet[n] + c];
        nb += back[n] * volume.Normals[3 * tet[n] + c];
      }
      NEAR(p[6 + c], nf, 1e-4, "normal at entry");
      NEAR(p[9 + c], nb, 1e-4, "normal at exit");
    }
  }
}

void TestOrthographic()
{
  const double spacings[3][3] = { { 1.0, 1.0, 0.5 }, { 0.7, 1.3, 0.9 }, { 1.0, 1.0, 1.0 } };
  int fans = 0, empty = 0;
  for (int lattice = 0; lattice < 3; ++lattice)
  {
    OneComplex volume(lattice < 2 ? bcc::ComplexLayout::BCC() : bcc::ComplexLayout::Cartesian());
    for (int view = 0; view < 60; ++view)
    {
      double toView[3][3];
      RandomRotation(toView);
      bcc::ViewTable table;
      table.Build(volume.Layout, spacings[lattice], toView);
      const double anchor[3] = { Uniform(-5, 5), Uniform(-5, 5), Uniform(-20, -5) };
      const bool shading = view % 2 == 0;
      const bcc::OrthographicFanEmitter emitter(volume.Source, table);
      for (int type = 0; type < volume.Layout.NumberOfTetrahedra; ++type)
      {
        bcc::FanStream s;
        s.Allocate(4, shading);
        const bool emitted = emitter.Emit(type, anchor, 0, s);
        CHECK(emitted == (table.Projection[type].Class != 0));
        if (!emitted)
        {
          CHECK(s.GetVertexCount() == 0 && s.GetIndexCount() == 0 && s.GetFanCount() == 0);
          ++empty;
          continue;
        }
        ++fans;
        CHECK(s.GetFanCount() == 1);
        Vec3 eye[4];
        const int outline = CheckFan(volume, table, anchor, type, s, eye);
        if (!outline)
        {
          continue;
        }
        // The vertical ray (towards -z) through the thick point.
        const float* thick = Vertex(s, 0);
        double t0, t1;
        std::array<double, 4> lEntry, lExit;
        const Vec3 top = { anchor[0] + table.Thick[type][0], anchor[1] + table.Thick[type][1], 100.0 };
        NEAR(thick[0], top[0], 1e-5, "thick point x");
        NEAR(thick[1], top[1], 1e-5, "thick point y");
        CHECK(Intersect(eye, top, Vec3{ 0, 0, -1 }, t0, t1, lEntry, lExit));
        NEAR(thick[2], 100.0 - t0, 1e-4, "entry depth");
        CheckThick(volume, s, type, t1 - t0, lEntry, lExit, shading);

        // The fan tiles the projected hull, and interpolating its vertices
        // reproduces the exact intersection anywhere inside it (up to the
        // vertices' float rounding, which grazing faces amplify).
        double fanArea = 0.0;
        for (int k = 0; k < outline; ++k)
        {
          const float* a = Vertex(s, 0);
          const float* b = Vertex(s, 1 + k);
          const float* c = Vertex(s, 1 + (k + 1) % outline);
          const double area = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
          fanArea += std::abs(area);
          for (int sample = 0; sample < 4; ++sample)
          {
            double w[3] = { Uniform(0.01, 1), Uniform(0.01, 1), Uniform(0.01, 1) };
            const double sum = w[0] + w[1] + w[2];
            double q[6] = { 0, 0, 0, 0, 0, 0 };
            for (int m = 0; m < 6; ++m)
            {
              q[m] = (w[0] * a[m] + w[1] * b[m] + w[2] * c[m]) / sum;
            }
            if (!Intersect(eye, Vec3{ q[0], q[1], 100.0 }, Vec3{ 0, 0, -1 }, t0, t1, lEntry, lExit))
            {
              CHECK(std::abs(area) < 1e-6); // only a sliver may miss by rounding
              continue;
            }
            double uf = 0.0, ub = 0.0;
            for (int n = 0; n < 4; ++n)
            {
              uf += lEntry[n] * volume.Values[volume.Layout.Tetrahedra[type][n]];
              ub += lExit[n] * volume.Values[volume.Layout.Tetrahedra[type][n]];
            }
            NEAR(q[2], 100.0 - t0, 2e-3, "interpolated entry depth");
            NEAR(q[5], t1 - t0, 2e-3, "interpolated chord");
            NEAR(q[3], uf, 2e-3, "interpolated scalar at entry");
            NEAR(q[4], ub, 2e-3, "interpolated scalar at exit");
          }
        }
        // The hull of the four projected vertices (the outline is convex).
        double hull = 0.0;
        for (int k = 0; k < outline; ++k)
        {
          const float* b = Vertex(s, 1 + k);
          const float* c = Vertex(s, 1 + (k + 1) % outline);
          hull += 0.5 * (b[0] * c[1] - b[1] * c[0]);
        }
        NEAR(fanArea, std::abs(hull), 1e-4, "fan area against the projected hull");
      }
    }
  }
  std::printf("orthographic: %d fans checked, %d types without projected area\n", fans, empty);
  CHECK(fans > 1000);
}

/** A perspective projection (row-major, clip = M eye), as glFrustum. */
void Perspective(double m[4][4], double nearPlane, double farPlane, double halfHeight)
{
  for (int r = 0; r < 4; ++r)
  {
    std::fill(m[r], m[r] + 4, 0.0);
  }
  m[0][0] = nearPlane / halfHeight;
  m[1][1] = nearPlane / halfHeight;
  m[2][2] = (farPlane + nearPlane) / (nearPlane - farPlane);
  m[2][3] = 2.0 * farPlane * nearPlane / (nearPlane - farPlane);
  m[3][2] = -1.0;
}

void TestPerspective()
{
  double projection[4][4];
  Perspective(projection, 0.5, 100.0, 0.3);
  int fans = 0;
  double chordError = 0.0;
  for (int lattice = 0; lattice < 2; ++lattice)
  {
    OneComplex volume(lattice == 0 ? bcc::ComplexLayout::BCC() : bcc::ComplexLayout::Cartesian());
    const double spacing[3] = { 1.0, 1.0, lattice == 0 ? 0.5 : 1.0 };
    for (int view = 0; view < 60; ++view)
    {
      double toView[3][3];
      RandomRotation(toView);
      bcc::ViewTable table;
      table.Build(volume.Layout, spacing, toView);
      const double anchor[3] = { Uniform(-2, 2), Uniform(-2, 2), Uniform(-12, -4) };
      const bool shading = view % 2 == 1;
      const bcc::PerspectiveFanEmitter emitter(volume.Source, table, projection);
      for (int type = 0; type < volume.Layout.NumberOfTetrahedra; ++type)
      {
        bcc::FanStream s;
        s.Allocate(4, shading);
        if (!emitter.Emit(type, anchor, 0, s))
        {
          CHECK(s.GetVertexCount() == 0 && s.GetFanCount() == 0);
          continue;
        }
        ++fans;
        Vec3 eye[4];
        const int outline = CheckFan(volume, table, anchor, type, s, eye);
        if (!outline)
        {
          continue;
        }
        // The ray from the eye through the thick vertex enters the tetrahedron there.
        const float* thick = Vertex(s, 0);
        const double distance =
          std::sqrt(thick[0] * thick[0] + thick[1] * thick[1] + thick[2] * thick[2]);
        const Vec3 d = { thick[0] / distance, thick[1] / distance, thick[2] / distance };
        double t0, t1;
        std::array<double, 4> lEntry, lExit;
        CHECK(Intersect(eye, Vec3{ 0, 0, 0 }, d, t0, t1, lEntry, lExit));
        NEAR(distance, t0, 1e-4, "perspective entry distance");
        CheckThick(volume, s, type, t1 - t0, lEntry, lExit, shading);
        chordError = std::max(chordError, std::abs(thick[5] - (t1 - t0)));
      }
      // Behind the eye: nothing.
      const double behind[3] = { anchor[0], anchor[1], 2.0 };
      bcc::FanStream s;
      s.Allocate(4, shading);
      for (int type = 0; type < volume.Layout.NumberOfTetrahedra; ++type)
      {
        CHECK(!emitter.Emit(type, behind, 0, s));
      }
      CHECK(s.GetVertexCount() == 0 && s.GetIndexCount() == 0);
    }
  }
  std::printf("perspective: %d fans checked, largest chord error %.3g\n", fans, chordError);
  CHECK(fans > 500);

  // Under an orthographic projection matrix both emitters give the same fans.
  double orthographic[4][4] = { { 0.2, 0, 0, 0 }, { 0, 0.25, 0, 0 }, { 0, 0, -0.02, -1.0 },
    { 0, 0, 0, 1 } };
  OneComplex volume(bcc::ComplexLayout::BCC());
  const double spacing[3] = { 1.0, 1.0, 0.5 };
  double largest = 0.0;
  for (int view = 0; view < 20; ++view)
  {
    double toView[3][3];
    RandomRotation(toView);
    bcc::ViewTable table;
    table.Build(volume.Layout, spacing, toView);
    const double anchor[3] = { Uniform(-2, 2), Uniform(-2, 2), Uniform(-12, -4) };
    const bcc::OrthographicFanEmitter a(volume.Source, table);
    const bcc::PerspectiveFanEmitter b(volume.Source, table, orthographic);
    for (int type = 0; type < 12; ++type)
    {
      bcc::FanStream sa, sb;
      sa.Allocate(4, true);
      sb.Allocate(4, true);
      const bool ea = a.Emit(type, anchor, 0, sa), eb = b.Emit(type, anchor, 0, sb);
      CHECK(ea == eb);
      if (!ea || !eb || sa.GetVertexCount() != sb.GetVertexCount())
      {
        CHECK(ea == eb);
        continue;
      }
      // The thick vertex is the same point; the outline may start elsewhere.
      for (int m = 0; m < 12; ++m)
      {
        largest = std::max(largest, static_cast<double>(std::abs(Vertex(sa, 0)[m] - Vertex(sb, 0)[m])));
        NEAR(Vertex(sa, 0)[m], Vertex(sb, 0)[m], 1e-4, "orthographic against perspective emitter");
      }
    }
  }
  std::printf("orthographic vs perspective emitter under an orthographic matrix: max %.2e\n", largest);
}

void TestStream()
{
  OneComplex volume(bcc::ComplexLayout::Cartesian());
  double toView[3][3];
  RandomRotation(toView);
  bcc::ViewTable table;
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  table.Build(volume.Layout, spacing, toView);
  const bcc::OrthographicFanEmitter emitter(volume.Source, table);
  bcc::FanStream s;
  s.Allocate(3, false);
  CHECK(!s.Full() && bcc::FanStream::VertexFloats(false) == 6 && bcc::FanStream::VertexFloats(true) == 12);
  const double anchor[3] = { 0, 0, -10 };
  int emitted = 0;
  for (int type = 0; type < 10 && !s.Full(); ++type)
  {
    emitted += emitter.Emit(type, anchor, 0, s) ? 1 : 0;
  }
  // Full once the fans could exceed capacity - 1 fans' worth of vertices.
  CHECK(s.Full() && s.GetVertexCount() >= 10 && s.GetFanCount() == emitted);
  const std::size_t vertices = s.GetVertexCount();
  CHECK(vertices <= 3 * bcc::FanStream::MaxFanVertices);
  s.Clear();
  CHECK(!s.Full() && s.GetVertexCount() == 0 && s.GetIndexCount() == 0 && s.GetFanCount() == emitted);
  s.Allocate(3, true);
  CHECK(s.GetFanCount() == 0 && s.GetShading());
}
}

int main()
{
  TestOrthographic();
  TestPerspective();
  TestStream();
  std::printf("largest deviation from the exact quantities: %.2e\n", MaxDeviation);
  std::printf("%s (%d failures)\n", Failures ? "FAILED" : "OK", Failures);
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
