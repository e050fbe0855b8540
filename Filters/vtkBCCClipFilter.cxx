#include "vtkBCCClipFilter.h"

#include "bccLattice.h"
#include "bccMarchingTetrahedra.h"
#include "vtkBCCFilterUtilities.h"
#include "vtkBCCImageData.h"
#include "vtkBCCSMPTools.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImplicitFunction.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bitset>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBCCClipFilter);
vtkCxxSetObjectMacro(vtkBCCClipFilter, ClipFunction, vtkImplicitFunction);

namespace
{
using bcc::Index;

// Work is done in this many blocks per pass, with a progress update after each.
constexpr int ProgressBlocks = 20;

/**
 * A range of storage index i per row (j, k) of the extent, the rows' ranges
 * concatenated into slots: row r = (k - k0) ny + (j - j0).
 */
struct RowRanges
{
  bcc::Extent Box;
  std::vector<Index> Lo, Hi, Offset; // per row: inclusive i range, first slot
  Index Total = 0;

  void Initialize(const bcc::Extent& box)
  {
    this->Box = box;
    const Index rows = box.Dimension(1) * box.Dimension(2);
    this->Lo.assign(rows, 0);
    this->Hi.assign(rows, -1);
    this->Offset.assign(rows + 1, 0);
  }
  Index NumberOfRows() const { return static_cast<Index>(this->Lo.size()); }
  Index Row(Index j, Index k) const
  {
    return (j - this->Box.Lo[1]) + this->Box.Dimension(1) * (k - this->Box.Lo[2]);
  }
  void Finish()
  {
    Index total = 0;
    for (Index r = 0; r < this->NumberOfRows(); ++r)
    {
      this->Offset[r] = total;
      total += std::max<Index>(0, this->Hi[r] - this->Lo[r] + 1);
    }
    this->Offset[this->NumberOfRows()] = total;
    this->Total = total;
  }
  /** Slot of in-extent sample (i, j, k), or -1 when outside its row's range. */
  Index Slot(Index i, Index j, Index k) const
  {
    const Index r = this->Row(j, k);
    return (i < this->Lo[r] || i > this->Hi[r]) ? -1 : this->Offset[r] + (i - this->Lo[r]);
  }
};

/** Flags over slots, set from several threads, with the rank of each slot. */
class RankedFlags
{
public:
  void Initialize(Index slots)
  {
    const Index words = (slots + 63) / 64;
    this->Words.reset(new std::atomic<std::uint64_t>[static_cast<std::size_t>(words)]);
    this->Before.assign(words + 1, 0);
    for (Index w = 0; w < words; ++w)
    {
      this->Words[w].store(0, std::memory_order_relaxed);
    }
    this->NumberOfWords = words;
  }
  void Set(Index slot)
  {
    const std::uint64_t bit = std::uint64_t(1) << (slot & 63);
    std::atomic<std::uint64_t>& word = this->Words[slot >> 6];
    if (!(word.load(std::memory_order_relaxed) & bit))
    {
      word.fetch_or(bit, std::memory_order_relaxed);
    }
  }
  bool Test(Index slot) const
  {
    return (this->Words[slot >> 6].load(std::memory_order_relaxed) >> (slot & 63)) & 1;
  }
  /** Counts the flags; call once, after every Set. */
  void Rank()
  {
    Index total = 0;
    for (Index w = 0; w < this->NumberOfWords; ++w)
    {
      this->Before[w] = total;
      total += static_cast<Index>(
        std::bitset<64>(this->Words[w].load(std::memory_order_relaxed)).count());
    }
    this->Before[this->NumberOfWords] = total;
  }
  Index Count() const { return this->Before[this->NumberOfWords]; }
  /** Number of set flags before `slot`. */
  Index RankOf(Index slot) const
  {
    const std::uint64_t below = (std::uint64_t(1) << (slot & 63)) - 1;
    return this->Before[slot >> 6] +
      static_cast<Index>(
        std::bitset<64>(this->Words[slot >> 6].load(std::memory_order_relaxed) & below).count());
  }

private:
  std::unique_ptr<std::atomic<std::uint64_t>[]> Words;
  std::vector<Index> Before;
  Index NumberOfWords = 0;
};

/** Clamped conversion of a (possibly huge) real index bound. */
Index ClampIndex(double v, Index lo, Index hi)
{
  if (!(v >= static_cast<double>(lo)))
  {
    return lo;
  }
  if (v >= static_cast<double>(hi))
  {
    return hi;
  }
  return static_cast<Index>(v);
}

/**
 * The i in [i0, i1] with A + B i >= lo (and <= hi): a conservative integer
 * range (one index wider on each side). Empty as lo > hi.
 */
void LinearRange(double A, double B, double lo, double hi, Index i0, Index i1, Index& first,
  Index& last)
{
  if (B == 0.0)
  {
    const bool all = A >= lo && A <= hi;
    first = all ? i0 : 1;
    last = all ? i1 : 0;
    return;
  }
  double a = (lo - A) / B, b = (hi - A) / B;
  if (a > b)
  {
    std::swap(a, b);
  }
  first = ClampIndex(std::floor(a) - 1.0, i0, i1 + 1);
  last = ClampIndex(std::ceil(b) + 1.0, i0 - 1, i1);
}

/** A vertex of a clipped tetrahedron: global key, output id, position. */
struct ClipVertex
{
  Index Key;
  Index Id;
  double X[3];
};

/** Signed volume (times 6) of four positions. */
double Orientation(const double* a, const double* b, const double* c, const double* d)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
    u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// The 6 symmetries of a prism (a0 a1 a2 | b0 b1 b2, lateral edges ai-bi)
// that bring vertex n to position 0 (Dompierre et al. 1999, Table 2).
constexpr int PrismRotation[6][6] = { { 0, 1, 2, 3, 4, 5 }, { 1, 2, 0, 4, 5, 3 },
  { 2, 0, 1, 5, 3, 4 }, { 3, 5, 4, 0, 2, 1 }, { 4, 3, 5, 1, 0, 2 }, { 5, 4, 3, 2, 1, 0 } };

/** The local edge (vtkTetra order, bcc::TetrahedronEdgeVertices) of two vertices. */
constexpr int LocalEdge[4][4] = { { -1, 0, 2, 3 }, { 0, -1, 1, 4 }, { 2, 1, -1, 5 },
  { 3, 4, 5, -1 } };

/** The clip of the implicit tetrahedra: per-sample values and the cases. */
struct Clipper
{
  bcc::Geometry Geometry;
  bcc::Extent Box;
  bcc::TetrahedronEnumeration Enumeration;
  bcc::PieceOwnership Ownership;
  bool OwnsAll = true;
  RowRanges PointRows, EdgeRows;
  std::vector<double> S; // signed clip value per point slot (inside: >= 0)
  RankedFlags UsedPoints, CutEdges;
  std::vector<Index> CellOffset; // per row of anchors: first output cell
  // Plane: unit normal, origin, side (+1, or -1 inside out) and the longest
  // tetrahedron edge R (the spread of the plane's values over a tetrahedron).
  bool Plane = false;
  // Inside: S >= 0, or S > 0 with InsideOut (S is then the negated function),
  // so that a sample exactly at the value is on the side of InsideOut off, as
  // in vtkTableBasedClipDataSet, and the two sides are complements.
  bool InsideOut = false;
  bool IsInside(double s) const { return this->InsideOut ? s > 0.0 : s >= 0.0; }
  double Normal[3] = { 0, 0, 1 }, Origin[3] = { 0, 0, 0 }, Sign = 1.0, Reach = 0.0;

  double PlaneValue(const double x[3]) const
  {
    return this->Sign *
      (this->Normal[0] * (x[0] - this->Origin[0]) + this->Normal[1] * (x[1] - this->Origin[1]) +
        this->Normal[2] * (x[2] - this->Origin[2]));
  }

  /**
   * Clips the tetrahedron of `stencil` anchored at (i, j, k). Count pass
   * (Write false): marks its used points and cut edges and returns the
   * number of output tetrahedra. Write pass: writes their point ids,
   * positively oriented, at `cell`.
   */
  template <bool Write, typename T>
  int Clip(const bcc::TetrahedronStencil& stencil, Index i, Index j, Index k, T* cell)
  {
    if (!this->OwnsAll && !this->Ownership.Owns(stencil.At(i, j, k)))
    {
      return 0;
    }
    Index ijk[4][3], slot[4];
    double s[4];
    int inside = 0, zero = 0;
    for (int n = 0; n < 4; ++n)
    {
      ijk[n][0] = i + stencil.Vertex[n][0];
      ijk[n][1] = j + stencil.Vertex[n][1];
      ijk[n][2] = k + stencil.Vertex[n][2];
      slot[n] = this->PointRows.Slot(ijk[n][0], ijk[n][1], ijk[n][2]);
      if (slot[n] < 0)
      {
        return 0; // far outside: so is every vertex
      }
      s[n] = this->S[slot[n]];
      if (std::isnan(s[n]))
      {
        return 0;
      }
      if (this->IsInside(s[n]))
      {
        inside |= 1 << n;
        zero += s[n] == 0.0 ? 1 : 0;
      }
    }
    const int numberInside = static_cast<int>(std::bitset<4>(inside).count());
    if (numberInside == 0 || (numberInside < 4 && zero == numberInside))
    {
      return 0; // nothing, or only a face, an edge or a vertex, is kept
    }
    if (numberInside == 4)
    {
      for (int n = 0; n < 4; ++n)
      {
        if (Write)
        {
          cell[n] = static_cast<T>(this->UsedPoints.RankOf(slot[n]));
        }
        else
        {
          this->UsedPoints.Set(slot[n]);
        }
      }
      return 1;
    }

    // The kept part's vertices: inside samples and cut points of edges.
    auto sample = [&](int n, ClipVertex& v) {
      v.Key = this->Box.PointId(ijk[n][0], ijk[n][1], ijk[n][2]);
      if (Write)
      {
        v.Id = this->UsedPoints.RankOf(slot[n]);
        this->Geometry.IndexToPosition(ijk[n][0], ijk[n][1], ijk[n][2], v.X);
      }
      else
      {
        this->UsedPoints.Set(slot[n]);
      }
    };
    auto cut = [&](int in, int out, ClipVertex& v) {
      if (s[in] == 0.0 || s[out] == 0.0)
      {
        sample(s[in] == 0.0 ? in : out, v); // the cut point is the sample itself
        return;
      }
      const int e = LocalEdge[in][out];
      const Index* owner = ijk[stencil.EdgeOwner[e]];
      const int direction = stencil.EdgeDirection[e];
      const Index edgeSlot =
        bcc::EdgesPerSite * this->EdgeRows.Slot(owner[0], owner[1], owner[2]) + direction;
      v.Key = this->Box.NumberOfSamples() +
        bcc::EdgesPerSite * this->Box.PointId(owner[0], owner[1], owner[2]) + direction;
      if (Write)
      {
        v.Id = this->UsedPoints.Count() + this->CutEdges.RankOf(edgeSlot);
        const double w = s[in] / (s[in] - s[out]);
        double a[3], b[3];
        this->Geometry.IndexToPosition(ijk[in][0], ijk[in][1], ijk[in][2], a);
        this->Geometry.IndexToPosition(ijk[out][0], ijk[out][1], ijk[out][2], b);
        for (int c = 0; c < 3; ++c)
        {
          v.X[c] = a[c] + w * (b[c] - a[c]);
        }
      }
      else
      {
        this->CutEdges.Set(edgeSlot);
      }
    };
    int in[3], out[3], ni = 0, no = 0;
    for (int n = 0; n < 4; ++n)
    {
      if (inside & (1 << n))
      {
        in[ni++] = n;
      }
      else
      {
        out[no++] = n;
      }
    }
    ClipVertex P[6];
    if (numberInside == 1)
    {
      sample(in[0], P[0]);
      for (int n = 0; n < 3; ++n)
      {
        cut(in[0], out[n], P[n + 1]);
      }
      if (Write)
      {
        this->Emit(P[0], P[1], P[2], P[3], cell);
      }
      return 1;
    }
    if (numberInside == 2)
    {
      // Prism (p, pu, pv | q, qu, qv), lateral edges p-q, pu-qu, pv-qv.
      sample(in[0], P[0]);
      cut(in[0], out[0], P[1]);
      cut(in[0], out[1], P[2]);
      sample(in[1], P[3]);
      cut(in[1], out[0], P[4]);
      cut(in[1], out[1], P[5]);
    }
    else
    {
      // Prism (p, q, r | pu, qu, ru), lateral edges p-pu, q-qu, r-ru.
      for (int n = 0; n < 3; ++n)
      {
        sample(in[n], P[n]);
        cut(in[n], out[0], P[n + 3]);
      }
    }
    return this->Prism<Write>(P, cell);
  }

  /** Three tetrahedra of a prism by the lowest-key diagonal rule; those
   * with a repeated vertex (a collapsed lateral edge) are left out. */
  template <bool Write, typename T>
  int Prism(const ClipVertex* P, T* cell)
  {
    int lowest = 0;
    for (int n = 1; n < 6; ++n)
    {
      lowest = P[n].Key < P[lowest].Key ? n : lowest;
    }
    const int* r = PrismRotation[lowest];
    const ClipVertex* v[6];
    for (int n = 0; n < 6; ++n)
    {
      v[n] = &P[r[n]];
    }
    const ClipVertex* tets[3][4];
    if (std::min(v[1]->Key, v[5]->Key) < std::min(v[2]->Key, v[4]->Key))
    {
      const ClipVertex* a[3][4] = { { v[0], v[1], v[2], v[5] }, { v[0], v[1], v[5], v[4] },
        { v[0], v[4], v[5], v[3] } };
      std::copy(&a[0][0], &a[0][0] + 12, &tets[0][0]);
    }
    else
    {
      const ClipVertex* a[3][4] = { { v[0], v[1], v[2], v[4] }, { v[0], v[4], v[2], v[5] },
        { v[0], v[4], v[5], v[3] } };
      std::copy(&a[0][0], &a[0][0] + 12, &tets[0][0]);
    }
    int emitted = 0;
    for (auto& tet : tets)
    {
      bool repeated = false;
      for (int m = 0; m < 4; ++m)
      {
        for (int n = m + 1; n < 4; ++n)
        {
          repeated = repeated || tet[m]->Key == tet[n]->Key;
        }
      }
      if (repeated)
      {
        continue;
      }
      if (Write)
      {
        this->Emit(*tet[0], *tet[1], *tet[2], *tet[3], cell + 4 * emitted);
      }
      ++emitted;
    }
    return emitted;
  }

  template <typename T>
  static void Emit(
    const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, const ClipVertex& d, T* cell)
  {
    const bool positive = Orientation(a.X, b.X, c.X, d.X) >= 0.0;
    cell[0] = static_cast<T>(a.Id);
    cell[1] = static_cast<T>(b.Id);
    cell[2] = static_cast<T>(positive ? c.Id : d.Id);
    cell[3] = static_cast<T>(positive ? d.Id : c.Id);
  }

  /**
   * Count pass (Write false) or write pass over the tetrahedra anchored in
   * row r = (j, k); returns the number of output cells. For a plane, each
   * stencil's anchors are restricted to those whose first vertex lies on the
   * kept side or within 2 R of the plane (the others are outside).
   */
  template <bool Write, typename T>
  Index ClipRow(Index r, T* cells, vtkIdType* sources)
  {
    const Index j = this->Box.Lo[1] + r % this->Box.Dimension(1);
    const Index k = this->Box.Lo[2] + r / this->Box.Dimension(1);
    const bcc::TetrahedronStencil* stencils = bcc::StencilsOfParity(bcc::Parity(k));
    Index produced = 0;
    for (int st = 0; st < 6; ++st)
    {
      const bcc::TetrahedronStencil& stencil = stencils[st];
      Index begin, end;
      if (!stencil.RowRange(this->Box, j, k, begin, end))
      {
        continue;
      }
      if (this->Plane)
      {
        double x[3];
        this->Geometry.IndexToPosition(
          stencil.Vertex[0][0], j + stencil.Vertex[0][1], k + stencil.Vertex[0][2], x);
        const double slope = this->Sign * this->Normal[0] * this->Geometry.Spacing[0];
        Index first, last;
        LinearRange(this->PlaneValue(x), slope, -2.0 * this->Reach,
          std::numeric_limits<double>::infinity(), begin, end - 1, first, last);
        begin = first;
        end = last + 1;
      }
      for (Index i = begin; i < end; ++i)
      {
        const int n = this->Clip<Write>(stencil, i, j, k, Write ? cells + 4 * produced : cells);
        if (Write && sources && n > 0)
        {
          const vtkIdType id = this->Enumeration.GetId(stencil.At(i, j, k));
          for (int c = 0; c < n; ++c)
          {
            sources[produced + c] = id;
          }
        }
        produced += n;
      }
    }
    return produced;
  }
};

/** Writes the cells of every row at its offset. */
template <typename T>
bool WriteCells(vtkAlgorithm* self, Clipper& clipper, T* connectivity, T* offsets,
  vtkIdType* sources, Index numberOfCells)
{
  offsets[numberOfCells] = static_cast<T>(4 * numberOfCells);
  vtkBCCSMPTools::For(0, numberOfCells, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      offsets[c] = static_cast<T>(4 * c);
    }
  });
  return bcc::ParallelForWithProgress(
    self, 0, clipper.PointRows.NumberOfRows(),
    [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType row = begin; row < end; ++row)
      {
        const Index at = clipper.CellOffset[row];
        clipper.ClipRow<true>(row, connectivity + 4 * at, sources ? sources + at : nullptr);
      }
    },
    0.6, 1.0, ProgressBlocks);
}

/**
 * Sets the clipper up for a vtkPlane: unit normal, origin, side and reach.
 * Reports an error on `self` and returns false for an unusable plane.
 */
bool SetUpPlane(vtkBCCClipFilter* self, vtkPlane* plane, Clipper& clipper)
{
  if (plane->GetTransform())
  {
    vtkErrorWithObjectMacro(self,
      "The clip plane has a transform: give the transformed origin and normal "
      "instead.");
    return false;
  }
  double n[3], o[3];
  plane->GetNormal(n);
  plane->GetOrigin(o);
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(o[0] + o[1] + o[2]))
  {
    vtkErrorWithObjectMacro(self,
      "The clip plane needs a finite, nonzero normal and a finite origin (normal ("
        << n[0] << ", " << n[1] << ", " << n[2] << "), origin (" << o[0] << ", " << o[1] << ", "
        << o[2] << ")).");
    return false;
  }
  clipper.Plane = true;
  for (int a = 0; a < 3; ++a)
  {
    clipper.Normal[a] = n[a] / length;
    clipper.Origin[a] = o[a];
  }
  clipper.Sign = self->GetInsideOut() ? -1.0 : 1.0;
  // The longest edge of a tetrahedron bounds the spread of the plane's
  // values over it.
  const double* h = clipper.Geometry.Spacing;
  const double diagonal = std::sqrt(0.25 * h[0] * h[0] + 0.25 * h[1] * h[1] + h[2] * h[2]);
  clipper.Reach = std::max({ std::abs(h[0]), std::abs(h[1]), std::abs(2.0 * h[2]), diagonal });
  return true;
}

/**
 * Per row of samples: the range that may be used (kept side, or within an
 * edge of the plane) and the range that may start a cut edge.
 */
void SetUpRowRanges(Clipper& clipper)
{
  const bcc::Extent& box = clipper.Box;
  clipper.PointRows.Initialize(box);
  clipper.EdgeRows.Initialize(box);
  const double inf = std::numeric_limits<double>::infinity();
  for (Index k = box.Lo[2]; k <= box.Hi[2]; ++k)
  {
    for (Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
    {
      const Index r = clipper.PointRows.Row(j, k);
      Index* pl = &clipper.PointRows.Lo[r];
      Index* ph = &clipper.PointRows.Hi[r];
      Index* el = &clipper.EdgeRows.Lo[r];
      Index* eh = &clipper.EdgeRows.Hi[r];
      if (!clipper.Plane)
      {
        *pl = *el = box.Lo[0];
        *ph = *eh = box.Hi[0];
        continue;
      }
      double x[3];
      clipper.Geometry.IndexToPosition(0, j, k, x);
      const double A = clipper.PlaneValue(x);
      const double B = clipper.Sign * clipper.Normal[0] * clipper.Geometry.Spacing[0];
      const double reach = 2.0 * clipper.Reach;
      LinearRange(A, B, -reach, inf, box.Lo[0], box.Hi[0], *pl, *ph);
      LinearRange(A, B, -reach, reach, box.Lo[0], box.Hi[0], *el, *eh);
    }
  }
  clipper.PointRows.Finish();
  clipper.EdgeRows.Finish();
}

/** The clip value of every sample in range: of the plane, or of `scalars`. */
void ComputeClipValues(Clipper& clipper, vtkDataArray* scalars, bool insideOut, double value)
{
  const bcc::Extent& box = clipper.Box;
  clipper.S.resize(clipper.PointRows.Total);
  vtkBCCSMPTools::For(0, clipper.PointRows.NumberOfRows(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType r = begin; r < end; ++r)
    {
      const Index j = box.Lo[1] + r % box.Dimension(1);
      const Index k = box.Lo[2] + r / box.Dimension(1);
      double* s = clipper.S.data() + clipper.PointRows.Offset[r];
      for (Index i = clipper.PointRows.Lo[r]; i <= clipper.PointRows.Hi[r]; ++i, ++s)
      {
        if (clipper.Plane)
        {
          double x[3];
          clipper.Geometry.IndexToPosition(i, j, k, x);
          *s = clipper.PlaneValue(x);
        }
        else
        {
          const double f = scalars->GetComponent(box.PointId(i, j, k), 0);
          *s = insideOut ? value - f : f - value;
        }
      }
    }
  });
}

/**
 * The peak bytes of a clip, estimated before the count pass (CheckMemoryBudget):
 * the work space (a double clip value per point slot, the flags of the slots and
 * of their cut edges) and the output of the `kept` samples inside the clip
 * (for a plane, the slots: the kept side and a tetrahedron's reach beyond it):
 * per kept sample one point (coordinates, source id, the point arrays) and the
 * Delaunay lattice's 6 tetrahedra (connectivity, offset and type, the source
 * tetrahedron and the cell arrays when passed). The points of the cut surface
 * come on top (bcc::AllocateTuples checks each array again when it is sized).
 */
double EstimateClipBytes(
  const Clipper& clipper, vtkBCCImageData* input, Index kept, bool passCellData)
{
  auto tupleBytes = [](vtkDataSetAttributes* attributes)
  {
    double bytes = 0.0;
    for (int a = 0; a < attributes->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = attributes->GetArray(a);
      const char* name = array ? array->GetName() : nullptr;
      if (array && !(name && std::string(name) == vtkDataSetAttributes::GhostArrayName()))
      {
        bytes += static_cast<double>(array->GetNumberOfComponents()) * array->GetDataTypeSize();
      }
    }
    return bytes;
  };
  const double cells = 6.0 * static_cast<double>(kept);
  const double ids = 4.0 * cells < std::numeric_limits<vtkTypeInt32>::max() &&
      static_cast<double>(kept) < std::numeric_limits<vtkTypeInt32>::max()
    ? 4.0
    : 8.0;
  const double perPoint = 3.0 * sizeof(double) + sizeof(vtkIdType) + tupleBytes(input->GetPointData());
  const double perCell = 5.0 * ids + 1.0 +
    (passCellData ? sizeof(vtkIdType) + tupleBytes(input->GetCellData()) : 0.0);
  const double work = (sizeof(double) + 0.25) * static_cast<double>(clipper.PointRows.Total) +
    0.25 * bcc::EdgesPerSite * static_cast<double>(clipper.EdgeRows.Total);
  return work + static_cast<double>(kept) * perPoint + cells * perCell;
}

/** The samples inside a clip by scalars (Clipper::IsInside of ComputeClipValues's values). */
Index CountInsideSamples(vtkDataArray* scalars, bool insideOut, double value)
{
  std::atomic<Index> inside(0);
  vtkBCCSMPTools::For(0, scalars->GetNumberOfTuples(), [&](vtkIdType begin, vtkIdType end) {
    Index count = 0;
    for (vtkIdType id = begin; id < end; ++id)
    {
      const double f = scalars->GetComponent(id, 0);
      count += (insideOut ? value - f > 0.0 : f - value >= 0.0) ? 1 : 0;
    }
    inside += count;
  });
  return inside.load();
}

/**
 * Count pass: the output cells per row of tetrahedra (turned into offsets),
 * used samples and cut edges (ranked). Returns false when aborted.
 */
bool CountCells(vtkAlgorithm* self, Clipper& clipper, Index& numberOfCells)
{
  const Index tetRows = clipper.PointRows.NumberOfRows();
  clipper.CellOffset.assign(tetRows + 1, 0);
  clipper.UsedPoints.Initialize(clipper.PointRows.Total);
  clipper.CutEdges.Initialize(bcc::EdgesPerSite * clipper.EdgeRows.Total);
  const bool counted = bcc::ParallelForWithProgress(
    self, 0, tetRows,
    [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType row = begin; row < end; ++row)
      {
        clipper.CellOffset[row] = clipper.ClipRow<false, vtkIdType>(row, nullptr, nullptr);
      }
    },
    0.0, 0.5, ProgressBlocks);
  if (!counted)
  {
    return false;
  }
  numberOfCells = 0;
  for (Index row = 0; row < tetRows; ++row)
  {
    const Index n = clipper.CellOffset[row];
    clipper.CellOffset[row] = numberOfCells;
    numberOfCells += n;
  }
  clipper.CellOffset[tetRows] = numberOfCells;
  clipper.UsedPoints.Rank();
  clipper.CutEdges.Rank();
  return true;
}

/**
 * Writes the points: used samples in slot order (with their input ids), then
 * cut edges in slot order (with their ends and weights). Returns false when
 * aborted.
 */
bool WritePoints(vtkAlgorithm* self, const Clipper& clipper, double* xyz, vtkIdList* sampleIds,
  vtkIdType* ends, double* weights)
{
  const bcc::Extent& box = clipper.Box;
  const Index numberOfSamplePoints = clipper.UsedPoints.Count();
  return bcc::ParallelForWithProgress(
    self, 0, clipper.PointRows.NumberOfRows(),
    [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType r = begin; r < end; ++r)
      {
        const Index j = box.Lo[1] + r % box.Dimension(1);
        const Index k = box.Lo[2] + r / box.Dimension(1);
        for (Index i = clipper.PointRows.Lo[r]; i <= clipper.PointRows.Hi[r]; ++i)
        {
          const Index slot = clipper.PointRows.Offset[r] + (i - clipper.PointRows.Lo[r]);
          if (clipper.UsedPoints.Test(slot))
          {
            const Index id = clipper.UsedPoints.RankOf(slot);
            clipper.Geometry.IndexToPosition(i, j, k, xyz + 3 * id);
            sampleIds->SetId(id, box.PointId(i, j, k));
          }
        }
        for (Index i = clipper.EdgeRows.Lo[r]; i <= clipper.EdgeRows.Hi[r]; ++i)
        {
          for (int direction = 0; direction < bcc::EdgesPerSite; ++direction)
          {
            const Index slot = bcc::EdgesPerSite *
                (clipper.EdgeRows.Offset[r] + (i - clipper.EdgeRows.Lo[r])) +
              direction;
            if (!clipper.CutEdges.Test(slot))
            {
              continue;
            }
            const Index id = clipper.CutEdges.RankOf(slot);
            const auto d = bcc::EdgeEndStorageOffset(direction, bcc::Parity(k));
            const Index ends0[3] = { i, j, k };
            const Index ends1[3] = { i + d[0], j + d[1], k + d[2] };
            const double s0 = clipper.S[clipper.PointRows.Slot(i, j, k)];
            const double s1 = clipper.S[clipper.PointRows.Slot(ends1[0], ends1[1], ends1[2])];
            // The cut point from the inside end, as the tetrahedra place it.
            const bool ownerInside = clipper.IsInside(s0);
            const Index* a = ownerInside ? ends0 : ends1;
            const Index* b = ownerInside ? ends1 : ends0;
            const double w = ownerInside ? s0 / (s0 - s1) : s1 / (s1 - s0);
            double xa[3], xb[3];
            clipper.Geometry.IndexToPosition(a[0], a[1], a[2], xa);
            clipper.Geometry.IndexToPosition(b[0], b[1], b[2], xb);
            double* x = xyz + 3 * (numberOfSamplePoints + id);
            for (int c = 0; c < 3; ++c)
            {
              x[c] = xa[c] + w * (xb[c] - xa[c]);
            }
            ends[2 * id] = box.PointId(a[0], a[1], a[2]);
            ends[2 * id + 1] = box.PointId(b[0], b[1], b[2]);
            weights[id] = w;
          }
        }
      }
    },
    0.5, 0.6, ProgressBlocks);
}

/**
 * Whether the input's cell data are passed: when there are some, one tuple
 * per tetrahedron (else a warning on `self`).
 */
bool PassesCellData(vtkAlgorithm* self, vtkCellData* inCellData, Index numberOfTetrahedra)
{
  if (inCellData->GetNumberOfArrays() == 0)
  {
    return false;
  }
  if (inCellData->GetNumberOfTuples() == numberOfTetrahedra)
  {
    return true;
  }
  vtkWarningWithObjectMacro(self, "The input's cell data have "
      << inCellData->GetNumberOfTuples() << " tuples, not one per tetrahedron ("
      << numberOfTetrahedra << "): not passed.");
  return false;
}

/** Outcome of BuildCells. */
enum class CellsResult
{
  Written,
  Aborted,
  OutOfMemory
};

/** Allocates offsets and connectivity of type ArrayT and writes the cells. */
template <typename ArrayT>
CellsResult BuildCells(vtkAlgorithm* self, Clipper& clipper, vtkIdType* sources,
  Index numberOfCells, vtkSmartPointer<vtkDataArray>& offsets,
  vtkSmartPointer<vtkDataArray>& connectivity)
{
  vtkNew<ArrayT> o, c;
  if (!bcc::AllocateTuples(self, o, numberOfCells + 1) ||
    !bcc::AllocateTuples(self, c, 4 * numberOfCells))
  {
    return CellsResult::OutOfMemory;
  }
  const bool written =
    WriteCells(self, clipper, c->GetPointer(0), o->GetPointer(0), sources, numberOfCells);
  offsets = o;
  connectivity = c;
  return written ? CellsResult::Written : CellsResult::Aborted;
}

/**
 * The output's attributes: point data copied at samples and interpolated
 * along cut edges, cell data of the source tetrahedra when `sourceCells` is
 * given, field data without the lattice description.
 */
void PassAttributes(vtkBCCImageData* bccInput, vtkUnstructuredGrid* output, vtkIdList* sampleIds,
  const vtkIdType* ends, const double* weights, Index numberOfEdgePoints, vtkIdList* sourceCells)
{
  const Index numberOfSamplePoints = sampleIds->GetNumberOfIds();
  vtkPointData* inPD = bccInput->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  // The input's ghost points do not apply: every output cell is owned.
  outPD->CopyFieldOff(vtkDataSetAttributes::GhostArrayName());
  outPD->InterpolateAllocate(inPD, numberOfSamplePoints + numberOfEdgePoints);
  if (numberOfSamplePoints > 0)
  {
    outPD->CopyData(inPD, sampleIds, vtkIdType(0));
  }
  for (Index e = 0; e < numberOfEdgePoints; ++e)
  {
    outPD->InterpolateEdge(
      inPD, numberOfSamplePoints + e, ends[2 * e], ends[2 * e + 1], weights[e]);
  }
  if (sourceCells)
  {
    vtkCellData* inCellData = bccInput->GetCellData();
    vtkCellData* outCD = output->GetCellData();
    outCD->CopyAllocate(inCellData, sourceCells->GetNumberOfIds());
    outCD->CopyData(inCellData, sourceCells, vtkIdType(0));
  }

  // Field data without the lattice description.
  vtkNew<vtkFieldData> fieldData;
  if (bccInput->GetFieldData())
  {
    fieldData->ShallowCopy(bccInput->GetFieldData());
  }
  fieldData->RemoveArray(vtkBCCImageData::GetLatticeArrayName());
  output->SetFieldData(fieldData);
}
}

//------------------------------------------------------------------------------
vtkBCCClipFilter::vtkBCCClipFilter()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkBCCClipFilter::~vtkBCCClipFilter()
{
  this->SetClipFunction(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkBCCClipFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->ClipFunction)
  {
    t = std::max(t, this->ClipFunction->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkBCCClipFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCClipFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  vtkSmartPointer<vtkBCCImageData> bccInput = bcc::GetBCCInput(this, input,
    "Clip Cartesian data with vtkTableBasedClipDataSet (ParaView's Clip), or "
    "resample it with vtkBCCResampleFromCartesian first.");
  if (!bccInput)
  {
    return 0;
  }

  Clipper clipper;
  clipper.InsideOut = this->InsideOut != 0;
  bccInput->GetLatticeGeometry(clipper.Geometry);
  bccInput->GetLatticeExtent(clipper.Box);
  clipper.Enumeration.SetExtent(clipper.Box);
  const bcc::Extent& box = clipper.Box;

  // The clip function: a plane, or the input scalars.
  vtkDataArray* scalars = nullptr;
  if (this->ClipFunction)
  {
    auto* plane = vtkPlane::SafeDownCast(this->ClipFunction);
    if (!plane)
    {
      vtkErrorMacro("The clip function is a " << this->ClipFunction->GetClassName()
                                              << ": BCC Clip clips by a vtkPlane or, with no "
                                                 "clip function, by scalars.");
      return 0;
    }
    if (!SetUpPlane(this, plane, clipper))
    {
      return 0;
    }
  }
  else
  {
    scalars = this->GetInputArrayToProcess(0, bccInput);
    if (!scalars)
    {
      vtkErrorMacro("Clipping by scalars needs a point array: the input has no "
        << (this->GetInputArrayInformation(0)->Has(vtkDataObject::FIELD_NAME())
               ? std::string("point array '") +
                 this->GetInputArrayInformation(0)->Get(vtkDataObject::FIELD_NAME()) + "'"
               : std::string("active point scalars"))
        << " (set a vtkPlane as clip function to clip by a plane).");
      return 0;
    }
    if (scalars->GetNumberOfTuples() != box.NumberOfSamples())
    {
      vtkErrorMacro("The scalars '" << (scalars->GetName() ? scalars->GetName() : "")
                                    << "' have " << scalars->GetNumberOfTuples()
                                    << " tuples for " << box.NumberOfSamples() << " samples.");
      return 0;
    }
  }

  std::string ownershipError;
  if (!vtkBCCImageData::GetPieceOwnership(bccInput, clipper.Ownership, &ownershipError))
  {
    vtkErrorMacro("Cannot tell which tetrahedra this piece owns: " << ownershipError << ".");
    return 0;
  }
  clipper.OwnsAll = clipper.Ownership.OwnsAll();

  SetUpRowRanges(clipper);
  // The memory budget before the passes over the tetrahedra (EstimateClipBytes).
  const Index kept = clipper.Plane
    ? clipper.PointRows.Total
    : CountInsideSamples(scalars, this->InsideOut != 0, this->Value);
  vtkCellData* inCellData = bccInput->GetCellData();
  const bool passesCellData = inCellData->GetNumberOfArrays() > 0 &&
    inCellData->GetNumberOfTuples() == clipper.Enumeration.NumberOfTetrahedra();
  if (!bcc::CheckMemoryBudget(this, EstimateClipBytes(clipper, bccInput, kept, passesCellData),
        std::string("BCC Clip's output (") + std::to_string(6 * kept) +
          " tetrahedra, 6 per sample inside the clip, and the cut surface) and work space",
        "clip a sub-volume (vtkBCCExtractVOI, \"BCC Extract Subset\" in ParaView) or cut it "
        "with BCC Slice",
        static_cast<double>(kept)))
  {
    output->Initialize();
    return 0;
  }
  ComputeClipValues(clipper, scalars, this->InsideOut != 0, this->Value);

  Index numberOfCells = 0;
  if (!CountCells(this, clipper, numberOfCells))
  {
    output->Initialize();
    return 1;
  }
  const Index numberOfSamplePoints = clipper.UsedPoints.Count();
  const Index numberOfEdgePoints = clipper.CutEdges.Count();
  const Index numberOfPoints = numberOfSamplePoints + numberOfEdgePoints;

  // Points: used samples in slot order, then cut edges in slot order.
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  vtkNew<vtkIdList> sampleIds;
  vtkNew<vtkIdTypeArray> edgeEnds;
  edgeEnds->SetNumberOfComponents(2);
  vtkNew<vtkDoubleArray> edgeWeights;
  if (!bcc::AllocateTuples(this, coordinates, numberOfPoints) ||
    !bcc::AllocateTuples(this, edgeEnds, numberOfEdgePoints) ||
    !bcc::AllocateTuples(this, edgeWeights, numberOfEdgePoints))
  {
    return 0;
  }
  sampleIds->SetNumberOfIds(numberOfSamplePoints);
  vtkIdType* ends = edgeEnds->GetPointer(0);
  double* weights = edgeWeights->GetPointer(0);
  if (!WritePoints(this, clipper, coordinates->GetPointer(0), sampleIds, ends, weights))
  {
    output->Initialize();
    return 1;
  }

  // Cells: 32-bit ids when they fit.
  vtkNew<vtkIdList> sourceCells;
  const bool passCellData =
    PassesCellData(this, bccInput->GetCellData(), clipper.Enumeration.NumberOfTetrahedra());
  if (passCellData)
  {
    sourceCells->SetNumberOfIds(numberOfCells);
  }
  vtkIdType* sources = passCellData ? sourceCells->GetPointer(0) : nullptr;
  const bool small = 4 * numberOfCells < std::numeric_limits<vtkTypeInt32>::max() &&
    numberOfPoints < std::numeric_limits<vtkTypeInt32>::max();
  vtkSmartPointer<vtkDataArray> offsets, connectivity;
  const CellsResult cellsResult = small
    ? BuildCells<vtkTypeInt32Array>(this, clipper, sources, numberOfCells, offsets, connectivity)
    : BuildCells<vtkTypeInt64Array>(this, clipper, sources, numberOfCells, offsets, connectivity);
  if (cellsResult == CellsResult::OutOfMemory)
  {
    return 0;
  }
  if (cellsResult == CellsResult::Aborted)
  {
    output->Initialize();
    return 1;
  }

  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  output->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  output->SetCells(VTK_TETRA, cells);

  PassAttributes(bccInput, output, sampleIds, ends, weights, numberOfEdgePoints,
    passCellData ? sourceCells.Get() : nullptr);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCClipFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ClipFunction: " << this->ClipFunction << "\n";
  os << indent << "Value: " << this->Value << "\n";
  os << indent << "InsideOut: " << (this->InsideOut ? "On" : "Off") << "\n";
}

//------------------------------------------------------------------------------
vtkTypeBool vtkBCCClipFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo)
{
  return bcc::ReportingOutOfMemory(
    this, outInfo, [&] { return this->Superclass::ProcessRequest(request, inInfo, outInfo); });
}
