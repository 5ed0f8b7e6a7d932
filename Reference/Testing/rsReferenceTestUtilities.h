/**
 * @file rsReferenceTestUtilities.h
 * @brief Small volumes for the reference renderer's tests.
 */
#ifndef rsReferenceTestUtilities_h
#define rsReferenceTestUtilities_h

#include "rsScene.h"

#include <vector>

namespace rs
{
namespace reftest
{

/** A homogeneous sphere sampled on an n^3 grid over [-1, 1]^3 (points inside get the values). */
struct SphereVolume
{
  Grid grid;
  std::vector<float> ss, sa;
  SphereVolume(int n, double radius, const glm::dvec3& sigma_s, const glm::dvec3& sigma_a)
  {
    this->grid.dims = { n, n, n };
    this->grid.origin = glm::dvec3(-1.0);
    this->grid.spacing = glm::dvec3(2.0 / (n - 1));
    const std::size_t np = this->grid.numberOfPoints();
    this->ss.assign(3 * np, 0.0f);
    this->sa.assign(3 * np, 0.0f);
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
        {
          const glm::dvec3 p = this->grid.origin + glm::dvec3(x, y, z) * this->grid.spacing;
          if (glm::length(p) > radius)
          {
            continue;
          }
          const std::size_t j = x + static_cast<std::size_t>(n) * (y + n * z);
          for (int c = 0; c < 3; ++c)
          {
            this->ss[3 * j + c] = static_cast<float>(sigma_s[c]);
            this->sa[3 * j + c] = static_cast<float>(sigma_a[c]);
          }
        }
  }
  MaterialVolume material() const
  {
    MaterialVolume m;
    m.grid = this->grid;
    m.sigma_s = this->ss.data();
    m.sigma_a = this->sa.data();
    return m;
  }
};

}
}

#endif
