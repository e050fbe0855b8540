/**
 * @file bccFanEmitter.h
 * @brief VTK-free fan emission of the projected-tetrahedra mapper: turns the
 *        visible tetrahedra of a view into indexed triangle fans (vertex and
 *        index streams) ready for upload.
 *
 * Each tetrahedron becomes one fan (Wittenbrink's fans: every vertex is sent
 * once): the thick vertex first, then the outline of its projection (3 or 4
 * vertices, from bccCellProjection.h's ProjectTetrahedron), indexed as the
 * triangles (thick, outline k, outline k + 1). A vertex holds its eye-space
 * position, the ramp (u_front, u_back, chord length) and, when shading, the
 * front and back normals (FanStream::VertexFloats()). The thick vertex
 * carries the scalars and normals at the entry and exit points of the ray
 * through it and the chord between them; an outline vertex carries its own
 * scalar and normal twice and a zero chord.
 *
 * - OrthographicFanEmitter reads everything view-dependent from the per-view
 *   ViewTable (the projection of each tetrahedron type is the same for every
 *   complex under an affine view): exact.
 * - PerspectiveFanEmitter projects each tetrahedron into normalized device
 *   coordinates, decomposes it there and carries the entry and exit weights
 *   back to eye space (perspective-correct barycentrics, so the thick
 *   vertex's chord and scalars are exact on the ray from the eye through it);
 *   tetrahedra with a vertex behind the eye are not drawn. The attributes are
 *   then interpolated linearly in screen space, an approximation for
 *   perspective views.
 *
 * Tested without VTK by Testing/Core/TestFanEmitter.cxx (the fans against
 * ray/tetrahedron intersection in both projections).
 */
#ifndef bccFanEmitter_h
#define bccFanEmitter_h

#include "bccCellProjection.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bcc
{

/** The vertex and index streams of a chunk of fans. */
class FanStream
{
public:
  static constexpr int MaxFanVertices = 5;  ///< thick vertex + 4 outline vertices
  static constexpr int MaxFanIndices = 12; ///< 4 triangles

  /** Floats per vertex: eye position, ramp (u_f, u_b, l), normals when shading. */
  static int VertexFloats(bool shading) { return shading ? 12 : 6; }

  /** Room for `fans` fans of the given layout; empties the stream and
   * resets FanCount (may throw std::bad_alloc). */
  void Allocate(std::size_t fans, bool shading)
  {
    this->Shading = shading;
    this->Capacity = fans;
    this->Vertices.resize(fans * MaxFanVertices * static_cast<std::size_t>(VertexFloats(shading)));
    this->Indices.resize(fans * MaxFanIndices);
    this->FanCount = 0;
    this->Clear();
  }

  /** Empties the vertex and index streams (after they were drawn). */
  void Clear()
  {
    this->VertexCount = 0;
    this->IndexCount = 0;
  }

  /** True when the stream should be drawn before the next fan. */
  bool Full() const
  {
    return this->VertexCount >= (this->Capacity - 1) * MaxFanVertices;
  }

  bool GetShading() const { return this->Shading; }
  std::size_t GetVertexCount() const { return this->VertexCount; }
  std::size_t GetIndexCount() const { return this->IndexCount; }
  const float* GetVertices() const { return this->Vertices.data(); }
  const std::uint32_t* GetIndices() const { return this->Indices.data(); }
  /** Fans appended since Allocate(). */
  std::int64_t GetFanCount() const { return this->FanCount; }

  /** Where the next vertex goes. */
  float* NextVertex()
  {
    return this->Vertices.data() + this->VertexCount * static_cast<std::size_t>(VertexFloats(this->Shading));
  }

  /** Writes one vertex at `out` and returns the position after it. */
  float* WriteVertex(float* out, const double p[3], float uf, float ub, float l, const float* nf,
    const float* nb) const
  {
    out[0] = static_cast<float>(p[0]);
    out[1] = static_cast<float>(p[1]);
    out[2] = static_cast<float>(p[2]);
    out[3] = uf;
    out[4] = ub;
    out[5] = l;
    if (!this->Shading)
    {
      return out + 6;
    }
    std::copy_n(nf, 3, out + 6);
    std::copy_n(nb, 3, out + 9);
    return out + 12;
  }

  /** Indexes the fan whose 1 + outlineCount vertices were just written. */
  void CloseFan(int outlineCount)
  {
    const std::uint32_t first = static_cast<std::uint32_t>(this->VertexCount);
    std::uint32_t* index = this->Indices.data() + this->IndexCount;
    for (int k = 0; k < outlineCount; ++k)
    {
      index[3 * k] = first;
      index[3 * k + 1] = first + 1 + static_cast<std::uint32_t>(k);
      index[3 * k + 2] = first + 1 + static_cast<std::uint32_t>((k + 1) % outlineCount);
    }
    this->IndexCount += 3 * static_cast<std::size_t>(outlineCount);
    this->VertexCount += 1 + static_cast<std::size_t>(outlineCount);
    ++this->FanCount;
  }

private:
  bool Shading = false;
  std::size_t Capacity = 0;
  std::vector<float> Vertices;
  std::vector<std::uint32_t> Indices;
  std::size_t VertexCount = 0;
  std::size_t IndexCount = 0;
  std::int64_t FanCount = 0;
};

/** What the emitters read about the volume. */
struct FanSource
{
  const ComplexLayout* Layout = nullptr;
  /** Sample-id offset of each complex vertex from the complex's anchor sample. */
  const std::int64_t* VertexDelta = nullptr;
  /** Normalised scalar of every sample. */
  const float* Values = nullptr;
  /** Unit normal (3 floats) of every sample; only read when the stream shades. */
  const float* Normals = nullptr;
};

/** Fans of an orthographic (affine) view, from its ViewTable. */
class OrthographicFanEmitter
{
public:
  OrthographicFanEmitter(const FanSource& source, const ViewTable& table)
    : Source(source)
    , Table(table)
  {
  }

  /**
   * Appends the fan of tetrahedron `type` of the complex whose anchor sample
   * is `base` and lies at `anchorEye`; nothing when its projection has no
   * area. Returns whether a fan was appended.
   */
  bool Emit(int type, const double anchorEye[3], std::int64_t base, FanStream& stream) const
  {
    const TetrahedronProjection& proj = this->Table.Projection[type];
    if (!proj.Class)
    {
      return false;
    }
    const bool shading = stream.GetShading();
    const auto& tet = this->Source.Layout->Tetrahedra[type];
    std::int64_t id[4];
    float u[4];
    for (int n = 0; n < 4; ++n)
    {
      id[n] = base + this->Source.VertexDelta[tet[n]];
      u[n] = this->Source.Values[static_cast<std::size_t>(id[n])];
    }
    double uf = 0.0, ub = 0.0;
    float nf[3] = { 0, 0, 0 }, nb[3] = { 0, 0, 0 };
    for (int n = 0; n < 4; ++n)
    {
      uf += proj.Front[n] * u[n];
      ub += proj.Back[n] * u[n];
      if (shading)
      {
        const float* g = this->Normal(id[n]);
        for (int c = 0; c < 3; ++c)
        {
          nf[c] += static_cast<float>(proj.Front[n]) * g[c];
          nb[c] += static_cast<float>(proj.Back[n]) * g[c];
        }
      }
    }
    const double* thickOffset = this->Table.Thick[type];
    const double thick[3] = { anchorEye[0] + thickOffset[0], anchorEye[1] + thickOffset[1],
      anchorEye[2] + thickOffset[2] };
    float* out = stream.WriteVertex(stream.NextVertex(), thick, static_cast<float>(uf),
      static_cast<float>(ub), static_cast<float>(proj.Thickness), nf, nb);
    for (int k = 0; k < proj.OutlineCount; ++k)
    {
      const int a = proj.Outline[k];
      const double* offset = this->Table.Vertex[tet[a]];
      const double p[3] = { anchorEye[0] + offset[0], anchorEye[1] + offset[1],
        anchorEye[2] + offset[2] };
      const float* na = shading ? this->Normal(id[a]) : nullptr;
      out = stream.WriteVertex(out, p, u[a], u[a], 0.0f, na, na);
    }
    stream.CloseFan(proj.OutlineCount);
    return true;
  }

private:
  const float* Normal(std::int64_t id) const
  {
    return this->Source.Normals + 3 * static_cast<std::size_t>(id);
  }

  const FanSource& Source;
  const ViewTable& Table;
};

/** Fans of a perspective view: each tetrahedron classified on its own. */
class PerspectiveFanEmitter
{
public:
  /** `eyeToClip`: the projection matrix, row-major (clip = M eye). The
   * table gives the eye-space vertex offsets of a complex. */
  PerspectiveFanEmitter(const FanSource& source, const ViewTable& table, const double eyeToClip[4][4])
    : Source(source)
    , Table(table)
    , EyeToClip(eyeToClip)
  {
  }

  /** As OrthographicFanEmitter::Emit(); also nothing when a vertex lies behind the eye. */
  bool Emit(int type, const double anchorEye[3], std::int64_t base, FanStream& stream) const
  {
    const bool shading = stream.GetShading();
    const auto& tet = this->Source.Layout->Tetrahedra[type];
    double eye[4][3], ndc[4][3], w[4];
    std::int64_t id[4];
    float u[4];
    for (int n = 0; n < 4; ++n)
    {
      id[n] = base + this->Source.VertexDelta[tet[n]];
      u[n] = this->Source.Values[static_cast<std::size_t>(id[n])];
      const double* offset = this->Table.Vertex[tet[n]];
      const double h[4] = { anchorEye[0] + offset[0], anchorEye[1] + offset[1],
        anchorEye[2] + offset[2], 1.0 };
      std::copy_n(h, 3, eye[n]);
      double q[4];
      for (int r = 0; r < 4; ++r)
      {
        const double* m = this->EyeToClip[r];
        q[r] = h[0] * m[0] + h[1] * m[1] + h[2] * m[2] + h[3] * m[3];
      }
      if (!(q[3] > 0.0))
      {
        return false; // behind the eye: not drawn
      }
      w[n] = q[3];
      ndc[n][0] = q[0] / q[3];
      ndc[n][1] = q[1] / q[3];
      ndc[n][2] = -q[2] / q[3]; // towards the viewer
    }
    TetrahedronProjection proj;
    if (!ProjectTetrahedron(ndc, proj))
    {
      return false;
    }
    double front[4], back[4];
    ToEyeWeights(proj.Front, w, front);
    ToEyeWeights(proj.Back, w, back);
    double pf[3] = { 0, 0, 0 }, pb[3] = { 0, 0, 0 };
    double uf = 0.0, ub = 0.0;
    float nf[3] = { 0, 0, 0 }, nb[3] = { 0, 0, 0 };
    for (int n = 0; n < 4; ++n)
    {
      for (int c = 0; c < 3; ++c)
      {
        pf[c] += front[n] * eye[n][c];
        pb[c] += back[n] * eye[n][c];
      }
      uf += front[n] * u[n];
      ub += back[n] * u[n];
      if (shading)
      {
        const float* g = this->Normal(id[n]);
        for (int c = 0; c < 3; ++c)
        {
          nf[c] += static_cast<float>(front[n]) * g[c];
          nb[c] += static_cast<float>(back[n]) * g[c];
        }
      }
    }
    const double chord2 = (pf[0] - pb[0]) * (pf[0] - pb[0]) + (pf[1] - pb[1]) * (pf[1] - pb[1]) +
      (pf[2] - pb[2]) * (pf[2] - pb[2]);
    const float l = static_cast<float>(std::sqrt(chord2));
    float* out = stream.WriteVertex(
      stream.NextVertex(), pf, static_cast<float>(uf), static_cast<float>(ub), l, nf, nb);
    for (int k = 0; k < proj.OutlineCount; ++k)
    {
      const int a = proj.Outline[k];
      const float* na = shading ? this->Normal(id[a]) : nullptr;
      out = stream.WriteVertex(out, eye[a], u[a], u[a], 0.0f, na, na);
    }
    stream.CloseFan(proj.OutlineCount);
    return true;
  }

  /** Perspective-correct barycentrics: NDC weights lambda become eye-space
   * weights (lambda_n / w_n) / sum(lambda_m / w_m) (w: the clip-space w), so
   * the entry and exit points lie on one ray from the eye. */
  static void ToEyeWeights(const double lambda[4], const double w[4], double out[4])
  {
    double sum = 0.0;
    for (int n = 0; n < 4; ++n)
    {
      out[n] = lambda[n] / w[n];
      sum += out[n];
    }
    for (int n = 0; n < 4; ++n)
    {
      out[n] /= sum;
    }
  }

private:
  const float* Normal(std::int64_t id) const
  {
    return this->Source.Normals + 3 * static_cast<std::size_t>(id);
  }

  const FanSource& Source;
  const ViewTable& Table;
  const double (*EyeToClip)[4];
};

} // namespace bcc

#endif
