// Flat xyz double arrays seen as the element buffers Far::PrimvarRefiner interpolates.
#pragma once

#include <cstddef>

namespace hamstrip::subdiv::detail
{

// PrimvarRefiner is a template over any buffer whose operator[](int) yields an element with
// Clear() and AddWithWeight(element, weight). hamstrip keeps positions as flat doubles (3 per
// vertex), so these are thin views returning proxies into that array: no copy, no casting of
// the array to a struct type. Weights are double (PrimvarRefinerReal<double>).

class ConstPoint3
{
  public:
    explicit ConstPoint3(const double* p) : p_(p) {}
    const double* data() const { return p_; }

  private:
    const double* p_;
};

class Point3
{
  public:
    explicit Point3(double* p) : p_(p) {}

    void Clear() { p_[0] = p_[1] = p_[2] = 0.0; }
    // From the source level.
    void AddWithWeight(const ConstPoint3& src, double weight) { add(src.data(), weight); }
    // From an already computed vertex of the destination level (edge and vertex points use the
    // new face points).
    void AddWithWeight(const Point3& src, double weight) { add(src.p_, weight); }

  private:
    void add(const double* s, double w)
    {
        p_[0] += w * s[0];
        p_[1] += w * s[1];
        p_[2] += w * s[2];
    }
    double* p_;
};

class ConstPoint3Buffer
{
  public:
    explicit ConstPoint3Buffer(const double* xyz) : xyz_(xyz) {}
    ConstPoint3 operator[](int i) const { return ConstPoint3(xyz_ + 3 * size_t(i)); }

  private:
    const double* xyz_;
};

class Point3Buffer
{
  public:
    explicit Point3Buffer(double* xyz) : xyz_(xyz) {}
    Point3 operator[](int i) const { return Point3(xyz_ + 3 * size_t(i)); }

  private:
    double* xyz_;
};

} // namespace hamstrip::subdiv::detail
