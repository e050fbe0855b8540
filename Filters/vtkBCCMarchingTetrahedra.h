/**
 * @file vtkBCCMarchingTetrahedra.h
 * @brief Private engine of BCC::Filters: marching tetrahedra on the implicit
 *        Delaunay tetrahedra of a BCC volume, shared by vtkBCCContourFilter
 *        (a sample array) and vtkBCCSliceFilter (the signed distance to a
 *        plane).
 *
 * The combinatorics (edge ids, stencils, case table) are those of
 * bccMarchingTetrahedra.h. The engine works row by row (a row is the samples
 * (., j, k)), in the manner of flying edges (Schroeder, Maynard and Geveci,
 * "Flying edges: A high-performance scalable isocontouring algorithm", LDAV
 * 2015):
 *
 * 1. Trim: each row reports the class (value >= iso) of its first and last
 *    samples and the range [Lo, Hi] outside which every sample has the class
 *    of its end (a scan for a sample array, a closed form for a plane).
 * 2. Window: a row's window is the range of anchors i whose tetrahedra or
 *    forward edges can be cut, from the trims of the rows they touch (j - 1
 *    to j + 1, k to k + 2); rows far from the iso-surface have none.
 * 3. Count: in its window, each sample's 7-bit mask of cut forward edges, the
 *    running count of cut edges along the row, and the triangles of the
 *    tetrahedra anchored in the row. The classes of the (at most 12) samples
 *    a site's 6 tetrahedra and 7 edges read are gathered into one word, so a
 *    site whose neighbourhood has one class is passed over at once.
 * 4. Prefix sums give every row's first output point and triangle, so the
 *    output is allocated once, exactly.
 * 5. Generate: each cut edge becomes one output point (its id is the row's
 *    first point plus the running count: points are merged without a
 *    locator), and each cut tetrahedron its triangles.
 *
 * Passes 1, 3 and 5 run in parallel over planes k (vtkBCCSMPTools), with
 * progress between blocks. Results do not depend on the thread count.
 *
 * A sample whose value is NaN is neither above nor below: its edges are not
 * cut and its tetrahedra give no triangles (a hole in the surface).
 */
#ifndef vtkBCCMarchingTetrahedra_h
#define vtkBCCMarchingTetrahedra_h

#include "bccMarchingTetrahedra.h"
#include "vtkBCCFilterUtilities.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

namespace bcc
{
/** What a row reports in pass 1 (see the file comment). */
struct RowTrim
{
  Index Lo = 0;         ///< first sample whose class differs from ClassLo
  Index Hi = -1;        ///< last sample whose class differs from ClassHi
  bool ClassLo = false; ///< class of the row's first sample
  bool ClassHi = false; ///< class of the row's last sample
  bool Changes = false; ///< false: every sample has the class ClassLo
};

/**
 * Calls functor(k0, k1) on sub-ranges of the planes [first, last) with
 * progress from progressStart to progressEnd: serially for small work (a
 * thread pool costs more than it saves there), else on vtkBCCSMPTools
 * threads in a few blocks (progress between blocks). `work` is the number of
 * samples the call visits. False when aborted.
 */
template <typename Functor>
bool ForPlanes(vtkAlgorithm* algorithm, Index first, Index last, Index work, Functor&& functor,
  double progressStart, double progressEnd)
{
  constexpr Index SerialWork = Index(1) << 16;
  if (work < SerialWork)
  {
    if (algorithm->GetAbortExecute())
    {
      return false;
    }
    functor(first, last);
    algorithm->UpdateProgress(progressEnd);
    return !algorithm->GetAbortExecute();
  }
  const int blocks = static_cast<int>(std::min<Index>(10, std::max<Index>(1, work >> 22)));
  return ParallelForWithProgress(algorithm, first, last, functor, progressStart, progressEnd, blocks);
}

/**
 * One iso-value's plan: windows, per-sample masks and running counts, and the
 * output offsets of every row. A Field has Class(pointId, i, row) (0 below,
 * 1 above, 2 NaN) and Value(pointId, i, row) (a double); the sample (i, j, k)
 * is point pointId of row (j, k). A Trim is a callable trim(j, k, RowTrim&),
 * called for every row before the field's classes are read.
 */
class MarchingTetrahedraPlan
{
public:
  /** Passes 1 to 4; false when aborted. */
  template <typename Field, typename Trim>
  bool Build(vtkAlgorithm* algorithm, const Extent& box, double iso, const Field& field,
    const Trim& trim, double progressStart, double progressEnd)
  {
    this->Box = box;
    this->Iso = iso;
    this->Nx = box.Dimension(0);
    this->Ny = box.Dimension(1);
    this->Nz = box.Dimension(2);
    this->Nxy = this->Nx * this->Ny;
    const Index rows = this->Ny * this->Nz;
    this->NumberOfPoints = this->NumberOfTriangles = 0;
    if (box.IsEmpty())
    {
      return true;
    }
    const double third = (progressEnd - progressStart) / 3.0;

    // 1. Trims.
    std::vector<RowTrim> trims(static_cast<size_t>(rows));
    if (!ForPlanes(
          algorithm, box.Lo[2], box.Hi[2] + 1, box.NumberOfSamples(),
          [&](vtkIdType k0, vtkIdType k1) {
            for (Index k = k0; k < k1; ++k)
            {
              for (Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
              {
                trim(j, k, trims[static_cast<size_t>(this->Row(j, k))]);
              }
            }
          },
          progressStart, progressStart + third))
    {
      return false;
    }

    // 2. Windows (cheap: per row, from at most 9 trims), then their offsets.
    this->W0.assign(static_cast<size_t>(rows), 0);
    this->W1.assign(static_cast<size_t>(rows), 0);
    ForPlanes(
      algorithm, box.Lo[2], box.Hi[2] + 1, 0,
      [&](vtkIdType k0, vtkIdType k1) {
        for (Index k = k0; k < k1; ++k)
        {
          for (Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
          {
            this->Window(trims, j, k);
          }
        }
      },
      progressStart + third, progressStart + third);
    this->WinOff.assign(static_cast<size_t>(rows) + 1, 0);
    for (Index r = 0; r < rows; ++r)
    {
      this->WinOff[r + 1] = this->WinOff[r] + (this->W1[r] - this->W0[r]);
    }
    // Every entry is written by pass 3 (no initialisation pass).
    this->Mask.reset(new unsigned char[static_cast<size_t>(this->WinOff[rows])]);
    this->Prefix.reset(new int[static_cast<size_t>(this->WinOff[rows])]);

    // 3. Count.
    this->MakeInteriorSetups();
    std::vector<Index> points(static_cast<size_t>(rows), 0), triangles(static_cast<size_t>(rows), 0);
    if (!ForPlanes(
          algorithm, box.Lo[2], box.Hi[2] + 1, this->WinOff[rows],
          [&](vtkIdType k0, vtkIdType k1) {
            for (Index k = k0; k < k1; ++k)
            {
              for (Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
              {
                this->CountRow(field, j, k, points, triangles);
              }
            }
          },
          progressStart + third, progressEnd))
    {
      return false;
    }

    // 4. Offsets.
    this->PointOff.assign(static_cast<size_t>(rows) + 1, 0);
    this->TriOff.assign(static_cast<size_t>(rows) + 1, 0);
    for (Index r = 0; r < rows; ++r)
    {
      this->PointOff[r + 1] = this->PointOff[r] + points[r];
      this->TriOff[r + 1] = this->TriOff[r] + triangles[r];
    }
    this->NumberOfPoints = this->PointOff[rows];
    this->NumberOfTriangles = this->TriOff[rows];
    return true;
  }

  /**
   * Pass 5. point(outId, ownerId, otherId, i, j, k, direction, t) is called
   * once per cut edge, owner (i, j, k) and t the position of the cut from the
   * owner (0) to the other end (1); triangles are written to
   * connectivity[3 * triangle + m] with point ids offset by pointBase,
   * reversed when `flip` (the core's triangles face the above side). False
   * when aborted.
   */
  template <typename Field, typename PointFn>
  bool Generate(vtkAlgorithm* algorithm, const Field& field, PointFn&& point,
    vtkIdType* connectivity, vtkIdType pointBase, bool flip, double progressStart,
    double progressEnd)
  {
    if (this->Box.IsEmpty())
    {
      return true;
    }
    return ForPlanes(
      algorithm, this->Box.Lo[2], this->Box.Hi[2] + 1, this->WinOff.back(),
      [&](vtkIdType k0, vtkIdType k1) {
        for (Index k = k0; k < k1; ++k)
        {
          for (Index j = this->Box.Lo[1]; j <= this->Box.Hi[1]; ++j)
          {
            this->GenerateRow(field, point, j, k, connectivity, pointBase, flip);
          }
        }
      },
      progressStart, progressEnd);
  }

  Index GetNumberOfPoints() const { return this->NumberOfPoints; }
  Index GetNumberOfTriangles() const { return this->NumberOfTriangles; }

private:
  Index Row(Index j, Index k) const
  {
    return (j - this->Box.Lo[1]) + this->Ny * (k - this->Box.Lo[2]);
  }

  void Window(const std::vector<RowTrim>& trims, Index j, Index k)
  {
    const Extent& box = this->Box;
    Index lo = box.Hi[0] + 1, hi = box.Lo[0] - 1;
    bool changes = false, first = true, classLo = false, classHi = false, fullLo = false,
         fullHi = false;
    for (Index dk = 0; dk <= 2 && k + dk <= box.Hi[2]; ++dk)
    {
      for (Index dj = -1; dj <= 1; ++dj)
      {
        if (j + dj < box.Lo[1] || j + dj > box.Hi[1])
        {
          continue;
        }
        const RowTrim& t = trims[static_cast<size_t>(this->Row(j + dj, k + dk))];
        if (first)
        {
          classLo = t.ClassLo;
          classHi = t.ClassHi;
          first = false;
        }
        fullLo = fullLo || t.ClassLo != classLo;
        fullHi = fullHi || t.ClassHi != classHi;
        if (t.Changes)
        {
          changes = true;
          lo = std::min(lo, t.Lo);
          hi = std::max(hi, t.Hi);
        }
      }
    }
    const size_t r = static_cast<size_t>(this->Row(j, k));
    if (!changes && !fullLo && !fullHi)
    {
      this->W0[r] = this->W1[r] = box.Lo[0];
      return;
    }
    // Left of lo (right of hi) every sample of these rows has the common
    // end class; an anchor's tetrahedra and edges reach one sample either way.
    const Index begin = fullLo ? box.Lo[0] : std::max(box.Lo[0], lo - 1);
    const Index last = fullHi ? box.Hi[0] : std::min(box.Hi[0], hi + 1);
    this->W0[r] = begin;
    this->W1[r] = std::max(begin, last + 1);
  }

  /** Per row and edge direction: the i range of owners whose edge is an
   * edge of a tetrahedron of the box (edges along the box faces may have
   * none: they are never output), and the point-id and row offsets of the
   * edge's other end. */
  struct EdgeReach
  {
    Index Begin = 0, End = 0; // [Begin, End)
    Index PointOffset = 0, RowOffset = 0, DI = 0;
  };
  /** A tetrahedron holding an edge: its stencil and the storage offset of
   * the edge's owner from the anchor. */
  struct EdgeTetrahedron
  {
    const TetrahedronStencil* Stencil;
    Index Offset[3];
  };
  /** The tetrahedra around an edge, by owner parity and direction. */
  static const std::vector<EdgeTetrahedron>& EdgeTetrahedra(int parity, int direction)
  {
    static const std::vector<std::vector<EdgeTetrahedron>> table = [] {
      std::vector<std::vector<EdgeTetrahedron>> t(2 * EdgesPerSite);
      for (const TetrahedronStencil& st : TetrahedronStencils())
      {
        for (int e = 0; e < 6; ++e)
        {
          const Index* off = st.Vertex[st.EdgeOwner[e]];
          const int ownerParity = static_cast<int>((st.AnchorParity + off[2]) & 1);
          t[ownerParity * EdgesPerSite + st.EdgeDirection[e]].push_back(
            EdgeTetrahedron{ &st, { off[0], off[1], off[2] } });
        }
      }
      return t;
    }();
    return table[parity * EdgesPerSite + direction];
  }
  void EdgeReaches(Index j, Index k, EdgeReach reach[EdgesPerSite]) const
  {
    for (int d = 0; d < EdgesPerSite; ++d)
    {
      const auto off = EdgeEndStorageOffset(d, Parity(k));
      EdgeReach& e = reach[d];
      e.DI = off[0];
      e.PointOffset = off[0] + this->Nx * off[1] + this->Nxy * off[2];
      e.RowOffset = off[1] + this->Ny * off[2];
      Index begin = this->Box.Hi[0] + 1, end = this->Box.Lo[0];
      for (const EdgeTetrahedron& et : EdgeTetrahedra(Parity(k), d))
      {
        Index b, f;
        if (et.Stencil->RowRange(this->Box, j - et.Offset[1], k - et.Offset[2], b, f))
        {
          // The union of these ranges is one range (each is the row less at
          // most one sample at either end).
          begin = std::min(begin, b + et.Offset[0]);
          end = std::max(end, f + et.Offset[0]);
        }
      }
      e.Begin = begin;
      e.End = std::max(begin, end);
    }
  }

  /** Per stencil of the row's parity: its anchor range in the row and the
   * offsets of its vertices. */
  struct StencilReach
  {
    const TetrahedronStencil* Stencil = nullptr;
    Index Begin = 0, End = 0; // [Begin, End), empty when the stencil leaves the box
    Index PointOffset[4] = {}, RowOffset[4] = {}, DI[4] = {};
  };
  void StencilReaches(Index j, Index k, StencilReach reach[6]) const
  {
    const TetrahedronStencil* stencils = StencilsOfParity(Parity(k));
    for (int s = 0; s < 6; ++s)
    {
      StencilReach& st = reach[s];
      st.Stencil = stencils + s;
      if (!stencils[s].RowRange(this->Box, j, k, st.Begin, st.End))
      {
        st.Begin = st.End = 0;
      }
      for (int v = 0; v < 4; ++v)
      {
        st.PointOffset[v] = stencils[s].VertexPointOffset(v, this->Nx, this->Nxy);
        st.RowOffset[v] = stencils[s].Vertex[v][1] + this->Ny * stencils[s].Vertex[v][2];
        st.DI[v] = stencils[s].Vertex[v][0];
      }
    }
  }

  /**
   * The samples that a site's six tetrahedra and seven edges read (at most
   * 12 distinct), gathered once per site into a bit word of classes; where
   * all of them have the same class nothing is cut. Valid for the anchors
   * [Begin, End) of a row whose stencils and edges all lie in the box.
   */
  struct Gather
  {
    int Count = 0;
    Index PointOffset[16] = {}, RowOffset[16] = {}, DI[16] = {};
    int Vertex[6][4] = {};
    int EdgeEnd[EdgesPerSite] = {};
    int Self = 0;
    Index Begin = 0, End = 0;
  };
  void MakeGather(
    Index k, const EdgeReach edges[EdgesPerSite], const StencilReach stencils[6], Gather& g) const
  {
    Index offsets[16][3];
    auto add = [&](Index di, Index dj, Index dk) {
      for (int n = 0; n < g.Count; ++n)
      {
        if (offsets[n][0] == di && offsets[n][1] == dj && offsets[n][2] == dk)
        {
          return n;
        }
      }
      offsets[g.Count][0] = di;
      offsets[g.Count][1] = dj;
      offsets[g.Count][2] = dk;
      g.PointOffset[g.Count] = di + this->Nx * dj + this->Nxy * dk;
      g.RowOffset[g.Count] = dj + this->Ny * dk;
      g.DI[g.Count] = di;
      return g.Count++;
    };
    g.Count = 0;
    g.Self = add(0, 0, 0);
    g.Begin = this->Box.Lo[0];
    g.End = this->Box.Hi[0] + 1;
    for (int s = 0; s < 6; ++s)
    {
      for (int v = 0; v < 4; ++v)
      {
        const Index* off = stencils[s].Stencil->Vertex[v];
        g.Vertex[s][v] = add(off[0], off[1], off[2]);
      }
      g.Begin = std::max(g.Begin, stencils[s].Begin);
      g.End = std::min(g.End, stencils[s].End);
    }
    for (int d = 0; d < EdgesPerSite; ++d)
    {
      const auto off = EdgeEndStorageOffset(d, Parity(k));
      g.EdgeEnd[d] = add(off[0], off[1], off[2]);
      g.Begin = std::max(g.Begin, edges[d].Begin);
      g.End = std::min(g.End, edges[d].End);
    }
  }

  /** Classes of the gathered samples of site (pid, i, row): bit n of
   * `above` and `nan` for sample n. */
  template <typename Field>
  static void Classes(const Field& field, const Gather& g, Index pid, Index i, Index row,
    unsigned& above, unsigned& nan)
  {
    above = nan = 0;
    for (int n = 0; n < g.Count; ++n)
    {
      const unsigned c =
        static_cast<unsigned>(field.Class(pid + g.PointOffset[n], i + g.DI[n], row + g.RowOffset[n]));
      above |= (c & 1u) << n;
      nan |= (c >> 1) << n;
    }
  }

  static int GatheredCase(const Gather& g, int s, unsigned above)
  {
    return static_cast<int>(((above >> g.Vertex[s][0]) & 1u) | (((above >> g.Vertex[s][1]) & 1u) << 1) |
      (((above >> g.Vertex[s][2]) & 1u) << 2) | (((above >> g.Vertex[s][3]) & 1u) << 3));
  }

  /** Case index of a tetrahedron, or -1 when a vertex is NaN. */
  template <typename Field>
  static int Case(const Field& field, const StencilReach& st, Index pid, Index i, Index row)
  {
    const int c0 = field.Class(pid + st.PointOffset[0], i + st.DI[0], row + st.RowOffset[0]);
    const int c1 = field.Class(pid + st.PointOffset[1], i + st.DI[1], row + st.RowOffset[1]);
    const int c2 = field.Class(pid + st.PointOffset[2], i + st.DI[2], row + st.RowOffset[2]);
    const int c3 = field.Class(pid + st.PointOffset[3], i + st.DI[3], row + st.RowOffset[3]);
    if ((c0 | c1 | c2 | c3) & 2)
    {
      return -1;
    }
    return c0 | (c1 << 1) | (c2 << 2) | (c3 << 3);
  }

  /**
   * Calls f(stencil index, case) for every cut tetrahedron anchored at site
   * (pid, i) of row `row`, and returns the site's mask of cut forward edges.
   */
  template <typename Field, typename F>
  static unsigned VisitSite(const Field& field, const Gather& g, const EdgeReach edges[EdgesPerSite],
    const StencilReach stencils[6], Index pid, Index i, Index row, F&& f)
  {
    if (i >= g.Begin && i < g.End)
    {
      unsigned above, nan;
      Classes(field, g, pid, i, row, above, nan);
      if (!nan)
      {
        if (above == 0 || above == (1u << g.Count) - 1u)
        {
          return 0;
        }
        const unsigned self = (above >> g.Self) & 1u;
        unsigned mask = 0;
        for (int d = 0; d < EdgesPerSite; ++d)
        {
          mask |= (((above >> g.EdgeEnd[d]) & 1u) ^ self) << d;
        }
        for (int s = 0; s < 6; ++s)
        {
          const int c = GatheredCase(g, s, above);
          if (c != 0 && c != 15)
          {
            f(s, c);
          }
        }
        return mask;
      }
    }
    // Near the box faces, or with NaN samples: edge by edge, tetrahedron by
    // tetrahedron.
    unsigned mask = 0;
    const int c0 = field.Class(pid, i, row);
    if (c0 < 2)
    {
      for (int d = 0; d < EdgesPerSite; ++d)
      {
        const EdgeReach& e = edges[d];
        if (i >= e.Begin && i < e.End)
        {
          const int c1 = field.Class(pid + e.PointOffset, i + e.DI, row + e.RowOffset);
          if (c1 != c0 && c1 < 2)
          {
            mask |= 1u << d;
          }
        }
      }
    }
    for (int s = 0; s < 6; ++s)
    {
      if (i >= stencils[s].Begin && i < stencils[s].End)
      {
        const int c = Case(field, stencils[s], pid, i, row);
        if (c > 0 && c != 15)
        {
          f(s, c);
        }
      }
    }
    return mask;
  }

  /** What a row's passes need: its edge and stencil ranges and gather. */
  struct RowSetup
  {
    EdgeReach Edges[EdgesPerSite];
    StencilReach Stencils[6];
    Gather G;
  };
  void MakeSetup(Index j, Index k, RowSetup& setup) const
  {
    this->EdgeReaches(j, k, setup.Edges);
    this->StencilReaches(j, k, setup.Stencils);
    this->MakeGather(k, setup.Edges, setup.Stencils, setup.G);
  }
  /** Rows two or more rows and planes away from the box faces share one
   * setup per parity (made once per plan); others get theirs in `local`. */
  bool IsInteriorRow(Index j, Index k) const
  {
    return j - 2 >= this->Box.Lo[1] && j + 2 <= this->Box.Hi[1] && k - 2 >= this->Box.Lo[2] &&
      k + 2 <= this->Box.Hi[2];
  }
  const RowSetup& SetupOf(Index j, Index k, RowSetup& local) const
  {
    const int parity = Parity(k);
    if (this->HasInterior[parity] && this->IsInteriorRow(j, k))
    {
      return this->Interior[parity];
    }
    this->MakeSetup(j, k, local);
    return local;
  }
  void MakeInteriorSetups()
  {
    for (int parity = 0; parity < 2; ++parity)
    {
      this->HasInterior[parity] = false;
      const Index j = this->Box.Lo[1] + 2;
      for (Index k = this->Box.Lo[2] + 2; k <= this->Box.Lo[2] + 3; ++k)
      {
        if (Parity(k) == parity && this->IsInteriorRow(j, k))
        {
          this->MakeSetup(j, k, this->Interior[parity]);
          this->HasInterior[parity] = true;
        }
      }
    }
  }

  template <typename Field>
  void CountRow(const Field& field, Index j, Index k, std::vector<Index>& points,
    std::vector<Index>& triangles)
  {
    const Index r = this->Row(j, k);
    const Index w0 = this->W0[r], w1 = this->W1[r];
    if (w0 >= w1)
    {
      return;
    }
    RowSetup local;
    const RowSetup& setup = this->SetupOf(j, k, local);
    const EdgeReach* edges = setup.Edges;
    const StencilReach* stencils = setup.Stencils;
    const Gather& g = setup.G;
    const Index rowPid = this->Box.PointId(this->Box.Lo[0], j, k) - this->Box.Lo[0];
    unsigned char* mask = this->Mask.get() + this->WinOff[r] - w0;
    int* prefix = this->Prefix.get() + this->WinOff[r] - w0;
    Index count = 0, tris = 0;
    auto tally = [&](int, int c) { tris += MarchingTetrahedraCase(c).NumberOfTriangles; };
    for (Index i = w0; i < w1; ++i)
    {
      const unsigned m = VisitSite(field, g, edges, stencils, rowPid + i, i, r, tally);
      mask[i] = static_cast<unsigned char>(m);
      prefix[i] = static_cast<int>(count);
      count += PopCount(m);
    }
    points[r] = count;
    triangles[r] = tris;
  }

  /** Output point id of the cut edge (owner (i, row), direction d). */
  Index PointOfEdge(Index i, Index row, int d) const
  {
    const Index local = this->WinOff[row] + (i - this->W0[row]);
    const unsigned mask = this->Mask[local];
    return this->PointOff[row] + this->Prefix[local] + PopCount(mask & ((1u << d) - 1u));
  }

  template <typename Field, typename PointFn>
  void GenerateRow(const Field& field, PointFn& point, Index j, Index k, vtkIdType* connectivity,
    vtkIdType pointBase, bool flip) const
  {
    const Index r = this->Row(j, k);
    const Index w0 = this->W0[r], w1 = this->W1[r];
    if (w0 >= w1 || (this->PointOff[r + 1] == this->PointOff[r] && this->TriOff[r + 1] == this->TriOff[r]))
    {
      return;
    }
    RowSetup local;
    const RowSetup& setup = this->SetupOf(j, k, local);
    const EdgeReach* edges = setup.Edges;
    const StencilReach* stencils = setup.Stencils;
    const Gather& g = setup.G;
    const Index rowPid = this->Box.PointId(this->Box.Lo[0], j, k) - this->Box.Lo[0];
    const unsigned char* mask = this->Mask.get() + this->WinOff[r] - w0;
    Index out = this->PointOff[r];
    for (Index i = w0; i < w1; ++i)
    {
      const unsigned m = mask[i];
      if (!m)
      {
        continue;
      }
      const Index pid = rowPid + i;
      const double v0 = field.Value(pid, i, r);
      for (int d = 0; d < EdgesPerSite; ++d)
      {
        if (m & (1u << d))
        {
          const EdgeReach& e = edges[d];
          const double v1 = field.Value(pid + e.PointOffset, i + e.DI, r + e.RowOffset);
          const double t = (this->Iso - v0) / (v1 - v0);
          point(out++, pid, pid + e.PointOffset, i, j, k, d, t);
        }
      }
    }

    vtkIdType* tri = connectivity + 3 * this->TriOff[r];
    Index i = w0;
    auto emit = [&](int s, int c) {
      const StencilReach& st = stencils[s];
      const TetrahedronStencil& stencil = *st.Stencil;
      const TetrahedronCase& tc = MarchingTetrahedraCase(c);
      for (int t = 0; t < tc.NumberOfTriangles; ++t)
      {
        vtkIdType ids[3];
        for (int q = 0; q < 3; ++q)
        {
          const int e = tc.Triangles[t][q];
          const int owner = stencil.EdgeOwner[e];
          ids[q] = pointBase +
            this->PointOfEdge(i + st.DI[owner], r + st.RowOffset[owner], stencil.EdgeDirection[e]);
        }
        tri[0] = ids[0];
        tri[1] = flip ? ids[2] : ids[1];
        tri[2] = flip ? ids[1] : ids[2];
        tri += 3;
      }
    };
    for (; i < w1; ++i)
    {
      VisitSite(field, g, edges, stencils, rowPid + i, i, r, emit);
    }
  }

  /** Set bits of a 7-bit edge mask. */
  static Index PopCount(unsigned m)
  {
    static const unsigned char bits[128] = { 0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4, 1, 2, 2,
      3, 2, 3, 3, 4, 2, 3, 3, 4, 3, 4, 4, 5, 1, 2, 2, 3, 2, 3, 3, 4, 2, 3, 3, 4, 3, 4, 4, 5, 2, 3, 3,
      4, 3, 4, 4, 5, 3, 4, 4, 5, 4, 5, 5, 6, 1, 2, 2, 3, 2, 3, 3, 4, 2, 3, 3, 4, 3, 4, 4, 5, 2, 3, 3,
      4, 3, 4, 4, 5, 3, 4, 4, 5, 4, 5, 5, 6, 2, 3, 3, 4, 3, 4, 4, 5, 3, 4, 4, 5, 4, 5, 5, 6, 3, 4, 4,
      5, 4, 5, 5, 6, 4, 5, 5, 6, 5, 6, 6, 7 };
    return bits[m & 127u];
  }

  Extent Box;
  double Iso = 0.0;
  Index Nx = 0, Ny = 0, Nz = 0, Nxy = 0;
  std::vector<Index> W0, W1, WinOff, PointOff, TriOff;
  RowSetup Interior[2];
  bool HasInterior[2] = { false, false };
  std::unique_ptr<unsigned char[]> Mask;
  std::unique_ptr<int[]> Prefix;
  Index NumberOfPoints = 0, NumberOfTriangles = 0;
};

/** World position of the cut at t along edge (owner (i, j, k), direction d). */
inline void EdgePosition(
  const Geometry& g, Index i, Index j, Index k, int d, double t, double x[3])
{
  const auto off = EdgeEndStorageOffset(d, Parity(k));
  double x0[3], x1[3];
  g.IndexToPosition(i, j, k, x0);
  g.IndexToPosition(i + off[0], j + off[1], k + off[2], x1);
  for (int a = 0; a < 3; ++a)
  {
    x[a] = x0[a] + t * (x1[a] - x0[a]);
  }
}

/** The output coordinates of n points, float or double, written by id from
 * any thread. */
class OutputCoordinates
{
public:
  /** false when the allocation failed. */
  bool Allocate(vtkAlgorithm* algorithm, bool doublePrecision, vtkIdType n)
  {
    if (doublePrecision)
    {
      this->Array = vtkSmartPointer<vtkDoubleArray>::New();
    }
    else
    {
      this->Array = vtkSmartPointer<vtkFloatArray>::New();
    }
    this->Array->SetNumberOfComponents(3);
    if (!AllocateTuples(algorithm, this->Array, n))
    {
      return false;
    }
    this->D = doublePrecision ? static_cast<double*>(this->Array->GetVoidPointer(0)) : nullptr;
    this->F = doublePrecision ? nullptr : static_cast<float*>(this->Array->GetVoidPointer(0));
    return true;
  }
  void Set(vtkIdType id, const double x[3]) const
  {
    if (this->D)
    {
      std::copy(x, x + 3, this->D + 3 * id);
    }
    else
    {
      for (int c = 0; c < 3; ++c)
      {
        this->F[3 * id + c] = static_cast<float>(x[c]);
      }
    }
  }
  vtkDataArray* GetArray() const { return this->Array; }

private:
  vtkSmartPointer<vtkDataArray> Array;
  double* D = nullptr;
  float* F = nullptr;
};

/** Triangle offsets 0, 3, 6, ... of n triangles (n + 1 entries). */
inline void FillTriangleOffsets(vtkIdType* offsets, vtkIdType n)
{
  auto fill = [offsets](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      offsets[c] = 3 * c;
    }
  };
  if (n < (vtkIdType(1) << 20))
  {
    fill(0, n + 1);
    return;
  }
  vtkBCCSMPTools::For(0, n + 1, fill);
}

/**
 * Resets `output` to the triangles (offsets, connectivity) on `coordinates`
 * with `pointData` (shallow-copied) as its point data; the shared ending of
 * the cut filters (BCC Contour, BCC Slice).
 */
inline void SetTriangleOutput(vtkPolyData* output, const OutputCoordinates& coordinates,
  vtkIdTypeArray* offsets, vtkIdTypeArray* connectivity, vtkPointData* pointData)
{
  output->Initialize();
  vtkNew<vtkPoints> points;
  points->SetData(coordinates.GetArray());
  output->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPolys(polys);
  output->GetPointData()->ShallowCopy(pointData);
}

/**
 * Linear interpolation of point arrays along cut edges: one output array per
 * input array (same type, components and name; integers rounded), written
 * at disjoint output ids from any thread.
 */
class EdgeAttributeInterpolator
{
public:
  /**
   * Adds to `out` an array of n tuples for every array of `in` except the
   * ghost array and `skip` (may be null); false when an allocation failed.
   */
  bool Initialize(vtkAlgorithm* algorithm, vtkPointData* in, vtkPointData* out, vtkIdType n,
    vtkDataArray* skip)
  {
    this->Arrays.clear();
    for (int a = 0; a < in->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = in->GetArray(a);
      if (!array || array == skip ||
        (array->GetName() &&
          std::strcmp(array->GetName(), vtkDataSetAttributes::GhostArrayName()) == 0))
      {
        continue;
      }
      Entry entry;
      entry.In = array;
      if (!array->HasStandardMemoryLayout())
      {
        auto copy = vtkSmartPointer<vtkDoubleArray>::New();
        copy->DeepCopy(array);
        entry.In = copy;
      }
      entry.Out = vtkSmartPointer<vtkDataArray>::Take(entry.In->NewInstance());
      entry.Out->SetName(array->GetName());
      entry.Out->SetNumberOfComponents(array->GetNumberOfComponents());
      if (!AllocateTuples(algorithm, entry.Out, n))
      {
        return false;
      }
      entry.Components = array->GetNumberOfComponents();
      entry.Type = entry.In->GetDataType();
      entry.InPointer = entry.In->GetVoidPointer(0);
      entry.OutPointer = entry.Out->GetVoidPointer(0);
      const int attribute = in->IsArrayAnAttribute(a);
      out->AddArray(entry.Out);
      if (attribute >= 0)
      {
        out->SetActiveAttribute(array->GetName(), attribute);
      }
      this->Arrays.push_back(entry);
    }
    return true;
  }

  /** out[id] = in[a] + t (in[b] - in[a]) for every array. */
  void Interpolate(Index id, Index a, Index b, double t) const
  {
    for (const Entry& e : this->Arrays)
    {
      switch (e.Type)
      {
        vtkTemplateMacro(Lerp(static_cast<const VTK_TT*>(e.InPointer),
          static_cast<VTK_TT*>(e.OutPointer), e.Components, id, a, b, t));
      }
    }
  }

private:
  template <typename T>
  static void Lerp(const T* in, T* out, int components, Index id, Index a, Index b, double t)
  {
    const T* va = in + components * a;
    const T* vb = in + components * b;
    T* o = out + components * id;
    for (int c = 0; c < components; ++c)
    {
      const double x = static_cast<double>(va[c]);
      o[c] = ConvertSample<T>(x + t * (static_cast<double>(vb[c]) - x));
    }
  }
  struct Entry
  {
    vtkSmartPointer<vtkDataArray> In, Out;
    const void* InPointer = nullptr;
    void* OutPointer = nullptr;
    int Components = 1, Type = 0;
  };
  std::vector<Entry> Arrays;
};
}

#endif
