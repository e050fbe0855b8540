// VTK-free core of the projected-tetrahedra mapper (thesis chapter 5).
//
// - ProjectTetrahedron: the Shirley-Tuchman decomposition of one tetrahedron
//   seen along -z (view coordinates, z towards the viewer): the projection
//   class (1: one vertex inside the triangle of the others, 3 triangles;
//   2: two opposite edges cross, 4 triangles), the outline in fan order and
//   the barycentric weights of the entry and exit points of the ray through
//   the thick point. Over every triangle of the fan the entry and exit
//   points, and with them the scalars of a linear field and the chord
//   length, are affine functions of the screen position, so rasterising
//   the fan with linear interpolation is exact for orthographic views.
// - ComplexLayout: the traversal complex of a lattice. BCC: the three
//   octahedra around the primary edges from a primary sample towards +x, +y,
//   +z (12 tetrahedra, 11 vertices; every Delaunay tetrahedron has exactly
//   one primary edge, so the complexes of all primary samples hold every
//   tetrahedron once). Cartesian: the cube split into 5 tetrahedra, in two
//   rotational states alternating with the parity of i + j + k so that the
//   face diagonals of neighbouring cubes match (Shirley and Tuchman 1990).
// - ViewTable: everything about a complex that, under an affine (orthographic)
//   view, does not depend on where the complex is: vertex and thick-point
//   offsets in view space, projections, sort depths and the back-to-front
//   order inside the complex (thesis section 5.4).
// - VisibleComplexes: the thesis's adaptation (section 5.6) of the 3D
//   adjacency structure of Orchard and Moeller: the visible complexes with a
//   bit mask of their visible tetrahedra, grouped in scanlines along the fast
//   axis and slices along the slow axis, for any assignment of the axes,
//   walked back to front.
// - SortByKey: an LSD radix sort for per-frame depth ordering.
#ifndef bccCellProjection_h
#define bccCellProjection_h

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace bcc
{

/** The decomposition of one projected tetrahedron (see the file comment). */
struct TetrahedronProjection
{
  int Class = 0;        ///< 1 or 2; 0 when the projection has no area
  int OutlineCount = 0; ///< 3 (class 1) or 4 (class 2)
  int Outline[4] = {};  ///< tetrahedron vertices around the outline
  double Front[4] = {}; ///< barycentric weights of the entry point (nearer the viewer)
  double Back[4] = {};  ///< barycentric weights of the exit point
  double Thickness = 0; ///< chord length through the thick point (view units)
};

namespace detail
{
inline double Orient2D(const double a[3], const double b[3], const double c[3])
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}
}

/**
 * Decomposes tetrahedron v (view coordinates, viewer towards +z, orthographic)
 * into its Shirley-Tuchman fan. The thick point is the crossing of the two
 * opposite edges whose projections cross (class 2), or the vertex whose
 * projection lies in the triangle of the other three (class 1). Ties on the
 * boundary between the classes (a vertex projecting onto an edge, looking
 * down an edge) go to class 1 and give zero-area triangles, which is the
 * same image. Returns false (Class 0) when the projected area vanishes.
 */
inline bool ProjectTetrahedron(const double v[4][3], TetrahedronProjection& out)
{
  out = TetrahedronProjection();
  double scale = 0.0;
  for (int n = 1; n < 4; ++n)
  {
    scale = std::max({ scale, std::abs(v[n][0] - v[0][0]), std::abs(v[n][1] - v[0][1]) });
  }
  const double areaTolerance = 1e-12 * scale * scale;
  double area = 0.0;
  static const int faces[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
  for (const auto& f : faces)
  {
    area = std::max(area, std::abs(detail::Orient2D(v[f[0]], v[f[1]], v[f[2]])));
  }
  if (!(area > areaTolerance))
  {
    return false;
  }

  // Class 2: opposite edges (a, b) and (c, d) whose projections cross inside.
  static const int pairs[3][4] = { { 0, 1, 2, 3 }, { 0, 2, 1, 3 }, { 0, 3, 1, 2 } };
  int best = -1;
  double bestInterior = 1e-9, bestS = 0.0, bestT = 0.0;
  for (int p = 0; p < 3; ++p)
  {
    const double* a = v[pairs[p][0]];
    const double* b = v[pairs[p][1]];
    const double* c = v[pairs[p][2]];
    const double* d = v[pairs[p][3]];
    const double e[2] = { b[0] - a[0], b[1] - a[1] };
    const double f[2] = { d[0] - c[0], d[1] - c[1] };
    const double den = e[0] * f[1] - e[1] * f[0];
    if (!(std::abs(den) > areaTolerance))
    {
      continue;
    }
    const double g[2] = { c[0] - a[0], c[1] - a[1] };
    const double s = (g[0] * f[1] - g[1] * f[0]) / den;
    const double t = (g[0] * e[1] - g[1] * e[0]) / den;
    const double interior = std::min({ s, 1.0 - s, t, 1.0 - t });
    if (interior > bestInterior)
    {
      best = p;
      bestInterior = interior;
      bestS = s;
      bestT = t;
    }
  }
  double first[4] = { 0, 0, 0, 0 }, second[4] = { 0, 0, 0, 0 };
  if (best >= 0)
  {
    const int a = pairs[best][0], b = pairs[best][1], c = pairs[best][2], d = pairs[best][3];
    out.Class = 2;
    out.OutlineCount = 4;
    out.Outline[0] = a;
    out.Outline[1] = c;
    out.Outline[2] = b;
    out.Outline[3] = d;
    first[a] = 1.0 - bestS;
    first[b] = bestS;
    second[c] = 1.0 - bestT;
    second[d] = bestT;
  }
  else
  {
    // Class 1: the vertex deepest inside the triangle of the other three.
    int thick = 0;
    double bestMin = -std::numeric_limits<double>::infinity();
    double lambda[3] = { 0, 0, 0 };
    for (int n = 0; n < 4; ++n)
    {
      const int* f = faces[n];
      const double whole = detail::Orient2D(v[f[0]], v[f[1]], v[f[2]]);
      if (!(std::abs(whole) > areaTolerance))
      {
        continue;
      }
      const double l0 = detail::Orient2D(v[n], v[f[1]], v[f[2]]) / whole;
      const double l1 = detail::Orient2D(v[f[0]], v[n], v[f[2]]) / whole;
      const double l2 = 1.0 - l0 - l1;
      const double m = std::min({ l0, l1, l2 });
      if (m > bestMin)
      {
        bestMin = m;
        thick = n;
        lambda[0] = l0;
        lambda[1] = l1;
        lambda[2] = l2;
      }
    }
    const int* f = faces[thick];
    out.Class = 1;
    out.OutlineCount = 3;
    for (int k = 0; k < 3; ++k)
    {
      out.Outline[k] = f[k];
      // Clamp tiny negative weights of a vertex that sits on the outline.
      second[f[k]] = std::max(0.0, lambda[k]);
    }
    const double sum = second[f[0]] + second[f[1]] + second[f[2]];
    for (int k = 0; k < 3; ++k)
    {
      second[f[k]] /= sum;
    }
    first[thick] = 1.0;
  }
  double z1 = 0.0, z2 = 0.0;
  for (int n = 0; n < 4; ++n)
  {
    z1 += first[n] * v[n][2];
    z2 += second[n] * v[n][2];
  }
  const bool firstInFront = z1 >= z2;
  for (int n = 0; n < 4; ++n)
  {
    out.Front[n] = firstInFront ? first[n] : second[n];
    out.Back[n] = firstInFront ? second[n] : first[n];
  }
  out.Thickness = std::abs(z1 - z2);
  return true;
}

/** The traversal complex of a lattice (see the file comment). */
struct ComplexLayout
{
  bool IsBCC = true;
  int NumberOfVertices = 0;
  /** Vertex offsets from the anchor in lattice units: doubled lattice
   * coordinates (X = 2i + p, Y = 2j + p, Z = k) on BCC, (i, j, k) on CC. */
  std::array<std::array<int, 3>, 11> Lattice{};
  /** The same offsets as sample-index offsets (di, dj, dk). */
  std::array<std::array<int, 3>, 11> Index{};
  /** Tetrahedron count: 12 on BCC, 10 on CC (states 0: 0-4, 1: 5-9). */
  int NumberOfTetrahedra = 0;
  std::array<std::array<int, 4>, 12> Tetrahedra{};
  /** Tetrahedra per complex (12 or 5) and the first tetrahedron of a state. */
  int TetrahedraPerComplex() const { return this->IsBCC ? 12 : 5; }
  int FirstTetrahedron(int state) const { return this->IsBCC ? 0 : 5 * state; }

  /** Position offset of a vertex for a lattice spacing (world axes). */
  void Position(int vertex, const double spacing[3], double x[3]) const
  {
    const double unit[3] = { this->IsBCC ? 0.5 : 1.0, this->IsBCC ? 0.5 : 1.0, 1.0 };
    for (int a = 0; a < 3; ++a)
    {
      x[a] = this->Lattice[vertex][a] * unit[a] * spacing[a];
    }
  }

  static ComplexLayout BCC()
  {
    ComplexLayout layout;
    layout.IsBCC = true;
    // Primary anchor and its +x, +y, +z neighbours, then the 7 secondary
    // sites (+-1, +-1, +-1) except (-1, -1, -1) that the 12 tetrahedra use.
    int count = 0;
    const int primary[4][3] = { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 }, { 0, 0, 2 } };
    for (const auto& p : primary)
    {
      layout.Lattice[count++] = { p[0], p[1], p[2] };
    }
    for (int z = -1; z <= 1; z += 2)
    {
      for (int y = -1; y <= 1; y += 2)
      {
        for (int x = -1; x <= 1; x += 2)
        {
          if (x < 0 && y < 0 && z < 0)
          {
            continue;
          }
          layout.Lattice[count++] = { x, y, z };
        }
      }
    }
    layout.NumberOfVertices = count;
    for (int n = 0; n < count; ++n)
    {
      const auto& L = layout.Lattice[n];
      const int p = L[2] & 1;
      layout.Index[n] = { (L[0] - p) / 2 - (L[0] - p < 0 && ((L[0] - p) & 1) ? 1 : 0),
        (L[1] - p) / 2 - (L[1] - p < 0 && ((L[1] - p) & 1) ? 1 : 0), L[2] };
    }
    // The 12 tetrahedra, in the numbering of bcc::Tetrahedron::Type():
    // type = 4 A + 2 (B == (A + 2) % 3) + (S > 0), vertices P, P + 2 e_A,
    // P + e_A - e_B + S e_C, P + e_A + e_B + S e_C.
    layout.NumberOfTetrahedra = 12;
    for (int type = 0; type < 12; ++type)
    {
      const int A = type / 4;
      const int B = (type & 2) ? (A + 2) % 3 : (A + 1) % 3;
      const int C = 3 - A - B;
      const int S = (type & 1) ? 1 : -1;
      std::array<int, 3> v[4];
      v[0] = { 0, 0, 0 };
      v[1] = { 0, 0, 0 };
      v[1][A] = 2;
      v[2] = { 0, 0, 0 };
      v[2][A] = 1;
      v[2][B] = -1;
      v[2][C] = S;
      v[3] = { 0, 0, 0 };
      v[3][A] = 1;
      v[3][B] = 1;
      v[3][C] = S;
      for (int n = 0; n < 4; ++n)
      {
        int found = -1;
        for (int m = 0; m < count; ++m)
        {
          if (layout.Lattice[m] == v[n])
          {
            found = m;
          }
        }
        layout.Tetrahedra[type][n] = found;
      }
    }
    return layout;
  }

  static ComplexLayout Cartesian()
  {
    ComplexLayout layout;
    layout.IsBCC = false;
    layout.NumberOfVertices = 8;
    for (int c = 0; c < 8; ++c)
    {
      layout.Lattice[c] = { c & 1, (c >> 1) & 1, (c >> 2) & 1 };
      layout.Index[c] = layout.Lattice[c];
    }
    // State 0: the central tetrahedron on the even corners (0, 3, 5, 6), a
    // corner tetrahedron at each odd corner with its three neighbours.
    // State 1: the mirror image (central on the odd corners 1, 2, 4, 7).
    layout.NumberOfTetrahedra = 10;
    for (int state = 0; state < 2; ++state)
    {
      std::array<int, 4> central;
      std::array<int, 4> corners;
      int nc = 0, nk = 0;
      for (int c = 0; c < 8; ++c)
      {
        const int parity = (c & 1) ^ ((c >> 1) & 1) ^ ((c >> 2) & 1);
        if (parity == state)
        {
          central[nc++] = c;
        }
        else
        {
          corners[nk++] = c;
        }
      }
      layout.Tetrahedra[5 * state] = central;
      for (int k = 0; k < 4; ++k)
      {
        const int c = corners[k];
        layout.Tetrahedra[5 * state + 1 + k] = { c, c ^ 1, c ^ 2, c ^ 4 };
      }
    }
    return layout;
  }
};

/** Circumcentre of a tetrahedron (x[4][3]); false when it is degenerate. */
inline bool Circumcentre(const double x[4][3], double c[3])
{
  double a[3][3], r[3];
  for (int n = 0; n < 3; ++n)
  {
    double s = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      a[n][k] = x[n + 1][k] - x[0][k];
      s += a[n][k] * a[n][k];
    }
    r[n] = 0.5 * s;
  }
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
    a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
    a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  if (!(std::abs(det) > 0.0))
  {
    return false;
  }
  double u[3];
  for (int col = 0; col < 3; ++col)
  {
    double m[3][3];
    for (int n = 0; n < 3; ++n)
    {
      for (int k = 0; k < 3; ++k)
      {
        m[n][k] = k == col ? r[n] : a[n][k];
      }
    }
    u[col] = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
               m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) /
      det;
  }
  for (int k = 0; k < 3; ++k)
  {
    c[k] = x[0][k] + u[k];
  }
  return true;
}

/**
 * The per-view tables of a complex (thesis section 5.4) for a linear map
 * `toView` (rows: view x, y, z; z towards the viewer) from world offsets.
 */
struct ViewTable
{
  double Vertex[11][3] = {};          ///< view offsets of the complex's vertices
  TetrahedronProjection Projection[12]; ///< per tetrahedron
  double Thick[12][3] = {};           ///< view offset of the thick point's entry point
  double SortDepth[12] = {};          ///< view z of the sort point (circumcentre / centroid)
  double SortPoint[12][3] = {};       ///< view offset of the sort point
  int Order[2][12] = {};              ///< back-to-front order inside a complex, per state
  int Slow = 2, Medium = 1, Fast = 0; ///< axes, the one most collinear with the view first
  int Direction[3] = { 1, 1, 1 };     ///< +1: increasing index runs back to front

  void Build(const ComplexLayout& layout, const double spacing[3], const double toView[3][3])
  {
    for (int n = 0; n < layout.NumberOfVertices; ++n)
    {
      double x[3];
      layout.Position(n, spacing, x);
      for (int r = 0; r < 3; ++r)
      {
        this->Vertex[n][r] = toView[r][0] * x[0] + toView[r][1] * x[1] + toView[r][2] * x[2];
      }
    }
    for (int t = 0; t < layout.NumberOfTetrahedra; ++t)
    {
      double v[4][3], w[4][3];
      for (int n = 0; n < 4; ++n)
      {
        const int id = layout.Tetrahedra[t][n];
        std::copy_n(this->Vertex[id], 3, v[n]);
        layout.Position(id, spacing, w[n]);
      }
      ProjectTetrahedron(v, this->Projection[t]);
      for (int r = 0; r < 3; ++r)
      {
        this->Thick[t][r] = 0.0;
        for (int n = 0; n < 4; ++n)
        {
          this->Thick[t][r] += this->Projection[t].Front[n] * v[n][r];
        }
      }
      // BCC: circumcentre (the power order); CC: centroid (exact inside a cube).
      double c[3] = { 0, 0, 0 };
      if (!layout.IsBCC || !Circumcentre(w, c))
      {
        for (int n = 0; n < 4; ++n)
        {
          for (int k = 0; k < 3; ++k)
          {
            c[k] += 0.25 * w[n][k];
          }
        }
      }
      for (int r = 0; r < 3; ++r)
      {
        this->SortPoint[t][r] = toView[r][0] * c[0] + toView[r][1] * c[1] + toView[r][2] * c[2];
      }
      this->SortDepth[t] = this->SortPoint[t][2];
    }
    const int states = layout.IsBCC ? 1 : 2;
    for (int state = 0; state < states; ++state)
    {
      const int first = layout.FirstTetrahedron(state);
      const int count = layout.TetrahedraPerComplex();
      int* order = this->Order[state];
      std::iota(order, order + count, first);
      std::stable_sort(order, order + count,
        [this](int a, int b) { return this->SortDepth[a] < this->SortDepth[b]; });
    }
    // Axes: world axis a moves view depth by toView[2][a] per unit.
    int axes[3] = { 0, 1, 2 };
    std::stable_sort(axes, axes + 3,
      [&](int a, int b) { return std::abs(toView[2][a]) > std::abs(toView[2][b]); });
    this->Slow = axes[0];
    this->Medium = axes[1];
    this->Fast = axes[2];
    for (int a = 0; a < 3; ++a)
    {
      this->Direction[a] = toView[2][a] >= 0.0 ? 1 : -1;
    }
  }
};

/**
 * The visible traversal complexes (thesis section 5.6): anchors on a grid of
 * Count[0] x Count[1] x Count[2] complexes, each stored with the bit mask of
 * its visible tetrahedra (bit n = tetrahedron n of its state) and its state.
 * Build() scans all complexes once (when the transfer function or the data
 * change); Arrange() groups the visible ones into slices (slow axis) of
 * scanlines (medium axis) of complexes (fast axis) for one assignment of the
 * axes, cached per assignment until the next Build().
 */
class VisibleComplexes
{
public:
  struct Complex
  {
    std::int32_t Anchor[3]; ///< complex grid coordinates
    std::uint16_t Mask;     ///< visible tetrahedra of the complex's state
    std::uint8_t State;     ///< rotational state (Cartesian), 0 on BCC
  };
  struct Run
  {
    std::int32_t Coordinate; ///< slice or scanline coordinate
    std::int32_t First;      ///< first scanline (of a slice) or entry (of a scanline)
    std::int32_t Count;
  };
  /** One assignment of the axes: slices of scanlines of complexes. */
  struct Arrangement
  {
    bool Valid = false;
    std::vector<Run> Slices;
    std::vector<Run> Scanlines;
    std::vector<std::int32_t> Entries; ///< indices into Complexes(), fast axis ascending
  };

  /**
   * Scans every complex of the grid; `classify(i, j, k, state)` returns the
   * visibility mask of complex (i, j, k) and sets its state.
   */
  template <class Classify>
  void Build(const std::int64_t count[3], Classify&& classify)
  {
    this->Items.clear();
    for (auto& a : this->Arrangements)
    {
      a = Arrangement();
    }
    this->TetrahedronCount = 0;
    for (int a = 0; a < 3; ++a)
    {
      this->Count[a] = std::max<std::int64_t>(0, count[a]);
    }
    for (std::int64_t k = 0; k < this->Count[2]; ++k)
    {
      for (std::int64_t j = 0; j < this->Count[1]; ++j)
      {
        for (std::int64_t i = 0; i < this->Count[0]; ++i)
        {
          int state = 0;
          const std::uint32_t mask = classify(i, j, k, state);
          if (mask)
          {
            Complex c;
            c.Anchor[0] = static_cast<std::int32_t>(i);
            c.Anchor[1] = static_cast<std::int32_t>(j);
            c.Anchor[2] = static_cast<std::int32_t>(k);
            c.Mask = static_cast<std::uint16_t>(mask);
            c.State = static_cast<std::uint8_t>(state);
            this->Items.push_back(c);
            this->TetrahedronCount += PopCount(mask);
          }
        }
      }
    }
  }

  const std::vector<Complex>& Complexes() const { return this->Items; }
  std::int64_t NumberOfVisibleTetrahedra() const { return this->TetrahedronCount; }

  /** The arrangement for slow, medium and fast axes (built on first use). */
  const Arrangement& Arrange(int slow, int medium, int fast)
  {
    Arrangement& a = this->Arrangements[PermutationIndex(slow, medium)];
    if (a.Valid)
    {
      return a;
    }
    const int axes[3] = { slow, medium, fast };
    std::vector<std::int32_t> order(this->Items.size());
    std::iota(order.begin(), order.end(), 0);
    // Stable counting sorts, least significant axis first.
    std::vector<std::int32_t> buffer(order.size());
    for (int level = 2; level >= 0; --level)
    {
      const int axis = axes[level];
      std::vector<std::int64_t> histogram(static_cast<std::size_t>(this->Count[axis]) + 1, 0);
      for (std::int32_t id : order)
      {
        ++histogram[static_cast<std::size_t>(this->Items[id].Anchor[axis]) + 1];
      }
      std::partial_sum(histogram.begin(), histogram.end(), histogram.begin());
      for (std::int32_t id : order)
      {
        buffer[static_cast<std::size_t>(histogram[this->Items[id].Anchor[axis]]++)] = id;
      }
      order.swap(buffer);
    }
    a.Entries = order;
    for (std::size_t n = 0; n < order.size(); ++n)
    {
      const Complex& c = this->Items[order[n]];
      const bool newSlice = a.Slices.empty() || a.Slices.back().Coordinate != c.Anchor[slow];
      if (newSlice)
      {
        a.Slices.push_back({ c.Anchor[slow], static_cast<std::int32_t>(a.Scanlines.size()), 0 });
      }
      if (newSlice || a.Scanlines.back().Coordinate != c.Anchor[medium])
      {
        a.Scanlines.push_back({ c.Anchor[medium], static_cast<std::int32_t>(n), 0 });
        ++a.Slices.back().Count;
      }
      ++a.Scanlines.back().Count;
    }
    a.Valid = true;
    return a;
  }

  /**
   * Calls visit(complexIndex) for every visible complex back to front:
   * along every axis from the far end towards eye[axis] (complex grid
   * coordinates; +-infinity for an orthographic view, whose sign says where
   * the viewer is), slices outermost. The complex containing the eye along
   * an axis comes last on that axis.
   */
  template <class Visit>
  void Traverse(int slow, int medium, int fast, const double eye[3], Visit&& visit)
  {
    const Arrangement& a = this->Arrange(slow, medium, fast);
    ForEachBackToFront(a.Slices, 0, static_cast<std::int64_t>(a.Slices.size()), eye[slow],
      [&](const Run& slice) {
        ForEachBackToFront(a.Scanlines, slice.First, slice.First + slice.Count, eye[medium],
          [&](const Run& scan) {
            ForEachIndexBackToFront(a.Entries, scan.First, scan.First + scan.Count, eye[fast],
              fast, visit);
          });
      });
  }

  /** Bytes held: the complexes and every arrangement built so far. */
  std::size_t MemorySize() const
  {
    std::size_t bytes = this->Items.capacity() * sizeof(Complex);
    for (const auto& a : this->Arrangements)
    {
      bytes += (a.Slices.capacity() + a.Scanlines.capacity()) * sizeof(Run) +
        a.Entries.capacity() * sizeof(std::int32_t);
    }
    return bytes;
  }

  /** Virtual complexes of an arrangement (scanlines + slices + 8 corners). */
  std::int64_t NumberOfVirtualComplexes(int slow, int medium, int fast)
  {
    const Arrangement& a = this->Arrange(slow, medium, fast);
    return static_cast<std::int64_t>(a.Slices.size() + a.Scanlines.size()) + 8;
  }

  static int PopCount(std::uint32_t m)
  {
    int n = 0;
    for (; m; m &= m - 1)
    {
      ++n;
    }
    return n;
  }

private:
  static int PermutationIndex(int slow, int medium) { return 2 * slow + (medium == (slow + 1) % 3 ? 0 : 1); }

  // Runs sorted ascending by Coordinate; a cell at c spans [c, c + 1).
  template <class F>
  static void ForEachBackToFront(
    const std::vector<Run>& runs, std::int64_t first, std::int64_t last, double eye, F&& f)
  {
    // Low side (c + 1 <= eye) ascending, high side (c >= eye) descending, the
    // run holding the eye last.
    std::int64_t split = first; // first run not entirely below the eye
    while (split < last && runs[split].Coordinate + 1.0 <= eye)
    {
      ++split;
    }
    for (std::int64_t n = first; n < split; ++n)
    {
      f(runs[n]);
    }
    std::int64_t containing = -1;
    for (std::int64_t n = last - 1; n >= split; --n)
    {
      if (runs[n].Coordinate < eye)
      {
        containing = n;
        continue;
      }
      f(runs[n]);
    }
    if (containing >= 0)
    {
      f(runs[containing]);
    }
  }

  template <class Visit>
  void ForEachIndexBackToFront(const std::vector<std::int32_t>& entries, std::int64_t first,
    std::int64_t last, double eye, int axis, Visit& visit) const
  {
    std::int64_t split = first;
    while (split < last && this->Items[entries[split]].Anchor[axis] + 1.0 <= eye)
    {
      ++split;
    }
    for (std::int64_t n = first; n < split; ++n)
    {
      visit(entries[n]);
    }
    std::int64_t containing = -1;
    for (std::int64_t n = last - 1; n >= split; --n)
    {
      if (this->Items[entries[n]].Anchor[axis] < eye)
      {
        containing = n;
        continue;
      }
      visit(entries[n]);
    }
    if (containing >= 0)
    {
      visit(entries[containing]);
    }
  }

  std::vector<Complex> Items;
  std::array<Arrangement, 6> Arrangements;
  std::int64_t Count[3] = { 0, 0, 0 };
  std::int64_t TetrahedronCount = 0;
};

/**
 * Sorts `values` by ascending float `keys` (stable LSD radix sort, 4 passes
 * of 8 bits on the order-preserving integer image of the keys; -0 and +0 are
 * equal, NaN keys sort last). `keys` and `values` are permuted together and
 * keep their original bits.
 */
inline void SortByKey(std::vector<float>& keys, std::vector<std::uint32_t>& values)
{
  const std::size_t n = keys.size();
  if (values.size() != n)
  {
    throw std::invalid_argument("SortByKey: keys and values differ in size");
  }
  std::vector<std::uint32_t> bits(n), bitsOut(n), valuesOut(n);
  std::vector<float> keysOut(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const float f = keys[i] == 0.0f ? 0.0f : keys[i]; // -0 -> +0
    std::uint32_t u;
    static_assert(sizeof(u) == sizeof(f), "float is 32 bits");
    std::copy_n(reinterpret_cast<const unsigned char*>(&f), sizeof(f),
      reinterpret_cast<unsigned char*>(&u));
    bits[i] = std::isnan(f) ? 0xFFFFFFFFu : ((u & 0x80000000u) ? ~u : (u | 0x80000000u));
  }
  for (int pass = 0; pass < 4; ++pass)
  {
    const int shift = 8 * pass;
    std::size_t histogram[257] = {};
    for (std::size_t i = 0; i < n; ++i)
    {
      ++histogram[((bits[i] >> shift) & 0xFFu) + 1];
    }
    for (int b = 0; b < 256; ++b)
    {
      histogram[b + 1] += histogram[b];
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t slot = histogram[(bits[i] >> shift) & 0xFFu]++;
      bitsOut[slot] = bits[i];
      valuesOut[slot] = values[i];
      keysOut[slot] = keys[i];
    }
    bits.swap(bitsOut);
    values.swap(valuesOut);
    keys.swap(keysOut);
  }
}

} // namespace bcc

#endif
