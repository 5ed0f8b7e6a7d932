/*
 * Init pass (Bernabei et al. 2012, Sec. III-A), on a grid padded with vacuum.
 *
 * Grids here are the material grid padded by `pad` points on every side
 * (dims = material dims + 2 pad). Outside the material grid the medium is
 * vacuum: n = 1, sigma_s = sigma_a = 0. Units: lengths are in voxel units h
 * (the smallest spacing), so gradients are per h and sigma is per h.
 *
 * Kernels:
 *   rs_pad_index       n (material grid) -> padded n, 1 outside
 *   rs_smooth_axis     one pass of a separable, normalised Gaussian along an axis
 *   rs_gradient        central differences of the smoothed n -> (dn/dx, dn/dy, dn/dz, n)
 *   rs_medium_points   points where light interacts: sigma_t > 0, n != 1 or grad n != 0
 *   rs_bending_points  points whose smoothed index is not exactly the vacuum's:
 *                      grad n != 0 or n != 1 (a ray step sampling it may bend)
 *   rs_dilate          3x3x3 max filter of a flag (the medium; the bending points)
 *   rs_cell_occupancy  a cell's bits (RS_CELL_MEDIUM, RS_CELL_BENDS): one of its
 *                      8 corners is flagged
 *   rs_brick_occupancy a brick of RS_BRICK^3 cells is occupied when one cell is
 *
 * Every kernel takes the grid's geometry and its own scalars in one
 * rs_init_params. Compile-time constants (-D): RS_BRICK (cells per brick
 * edge). Needs rsDeviceTypes.h and rsCommon.cl before it (rs_lin, the padded
 * grid's dimensions).
 */

/* Copies n of the material grid into the padded grid; vacuum (n = 1) outside. */
__kernel void rs_pad_index(__global const float* n_in, __global float* n_pad, rs_init_params p)
{
  const int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  const int4 dims = p.volume.dims;
  const int pad = p.volume.pad;
  const int4 pd = rs_padded_dims(dims, pad);
  if (i >= pd.x || j >= pd.y || k >= pd.z)
  {
    return;
  }
  const int a = i - pad, b = j - pad, c = k - pad;
  float n = 1.0f;
  if (a >= 0 && b >= 0 && c >= 0 && a < dims.x && b < dims.y && c < dims.z)
  {
    n = n_in[rs_lin(a, b, c, dims)];
  }
  n_pad[rs_lin(i, j, k, pd)] = n;
}

/* Separable Gaussian; samples past the padded grid are vacuum (n = 1). The
 * weights sum to one, so a uniform field is reproduced and a linear one too. */
__kernel void rs_smooth_axis(__global const float* src, __global float* dst,
  __constant float* weights, rs_init_params p)
{
  const int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  const int4 pd = rs_padded_dims(p.volume.dims, p.volume.pad);
  const int radius = p.radius, axis = p.axis;
  if (i >= pd.x || j >= pd.y || k >= pd.z)
  {
    return;
  }
  float sum = 0.0f;
  for (int o = -radius; o <= radius; ++o)
  {
    int ii = i, jj = j, kk = k, len, pos;
    if (axis == 0)
    {
      ii += o;
      pos = ii;
      len = pd.x;
    }
    else if (axis == 1)
    {
      jj += o;
      pos = jj;
      len = pd.y;
    }
    else
    {
      kk += o;
      pos = kk;
      len = pd.z;
    }
    const float s = (pos >= 0 && pos < len) ? src[rs_lin(ii, jj, kk, pd)] : 1.0f;
    sum += weights[o + radius] * s;
  }
  dst[rs_lin(i, j, k, pd)] = sum;
}

/* grad n by central differences (per voxel unit h: inv_2h = h / (2 spacing));
 * on the outermost padded layer n is exactly 1 on both sides, so zero there. */
__kernel void rs_gradient(__global const float* n_s, __global float4* grad_n, rs_init_params p)
{
  const int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  const int4 pd = rs_padded_dims(p.volume.dims, p.volume.pad);
  const float4 inv_2h = p.inv_2h;
  if (i >= pd.x || j >= pd.y || k >= pd.z)
  {
    return;
  }
  const int id = rs_lin(i, j, k, pd);
  float4 g = (float4)(0.0f, 0.0f, 0.0f, n_s[id]);
  if (i > 0 && i < pd.x - 1)
  {
    g.x = (n_s[id + 1] - n_s[id - 1]) * inv_2h.x;
  }
  if (j > 0 && j < pd.y - 1)
  {
    g.y = (n_s[id + pd.x] - n_s[id - pd.x]) * inv_2h.y;
  }
  if (k > 0 && k < pd.z - 1)
  {
    g.z = (n_s[id + pd.x * pd.y] - n_s[id - pd.x * pd.y]) * inv_2h.z;
  }
  grad_n[id] = g;
}

/* A padded point is "medium" when light can interact with it: it extinguishes
 * (sigma_t > 0 in some channel) or refracts (n != 1 or grad n != 0). */
__kernel void rs_medium_points(__global const float4* fields, __global const float4* grad_n,
  __global uchar* medium, rs_init_params p)
{
  const int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  const int4 dims = p.volume.dims;
  __global const float4* sigma_s = rs_field(fields, RS_FIELD_SIGMA_S, dims);
  __global const float4* sigma_a = rs_field(fields, RS_FIELD_SIGMA_A, dims);
  const int pad = p.volume.pad;
  const float eps = p.eps;
  const int4 pd = rs_padded_dims(dims, pad);
  if (i >= pd.x || j >= pd.y || k >= pd.z)
  {
    return;
  }
  const int id = rs_lin(i, j, k, pd);
  const float4 g = grad_n[id];
  uchar m = (fabs(g.w - 1.0f) > eps || fabs(g.x) + fabs(g.y) + fabs(g.z) > eps) ? 1 : 0;
  const int a = i - pad, b = j - pad, c = k - pad;
  if (a >= 0 && b >= 0 && c >= 0 && a < dims.x && b < dims.y && c < dims.z)
  {
    const int q = rs_lin(a, b, c, dims);
    const float4 st = sigma_s[q] + sigma_a[q];
    if (st.x > 0.0f || st.y > 0.0f || st.z > 0.0f)
    {
      m = 1;
    }
  }
  medium[id] = m;
}

/* Points where a ray step's gradient sample can differ from (0, 0, 0, 1):
 * any nonzero grad n or n != 1, exactly (no tolerance). Dilated by the host
 * as far as half a step reaches, the cells without any of them step straight
 * (rs_straight_step) with the result of the full step. */
__kernel void rs_bending_points(__global const float4* grad_n, __global uchar* bend, rs_init_params p)
{
  const int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  const int4 pd = rs_padded_dims(p.volume.dims, p.volume.pad);
  if (i >= pd.x || j >= pd.y || k >= pd.z)
  {
    return;
  }
  const int id = rs_lin(i, j, k, pd);
  const float4 g = grad_n[id];
  bend[id] = (g.x != 0.0f || g.y != 0.0f || g.z != 0.0f || g.w != 1.0f) ? 1 : 0;
}

/* 3x3x3 max filter: points next to the medium get flagged too, so the dual
 * voxel of every flagged point lies inside occupied cells (see rsMarch.cl). */
__kernel void rs_dilate(__global const uchar* src, __global uchar* dst, rs_init_params p)
{
  const int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  const int4 pd = rs_padded_dims(p.volume.dims, p.volume.pad);
  if (i >= pd.x || j >= pd.y || k >= pd.z)
  {
    return;
  }
  uchar m = 0;
  for (int c = max(k - 1, 0); c <= min(k + 1, pd.z - 1); ++c)
  {
    for (int b = max(j - 1, 0); b <= min(j + 1, pd.y - 1); ++b)
    {
      for (int a = max(i - 1, 0); a <= min(i + 1, pd.x - 1); ++a)
      {
        m |= src[rs_lin(a, b, c, pd)];
      }
    }
  }
  dst[rs_lin(i, j, k, pd)] = m;
}

/* Cells of the padded grid: (pd - 1) per axis. A cell holds medium when one
 * of its corners is flagged, and bends rays when one is a (dilated) bending
 * point. */
__kernel void rs_cell_occupancy(__global const uchar* flag, __global const uchar* bend,
  __global uchar* occ, rs_init_params p)
{
  const int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  const int4 pd = rs_padded_dims(p.volume.dims, p.volume.pad);
  const int4 cd = rs_cell_dims(pd);
  if (i >= cd.x || j >= cd.y || k >= cd.z)
  {
    return;
  }
  uchar m = 0, b = 0;
  for (int c = 0; c < 2; ++c)
  {
    for (int bb = 0; bb < 2; ++bb)
    {
      for (int a = 0; a < 2; ++a)
      {
        const int q = rs_lin(i + a, j + bb, k + c, pd);
        m |= flag[q];
        b |= bend[q];
      }
    }
  }
  occ[rs_lin(i, j, k, cd)] = (m ? RS_CELL_MEDIUM : 0) | (b ? RS_CELL_BENDS : 0);
}

/* Bricks of RS_BRICK^3 cells, for skipping empty space quickly: 1 where a
 * cell holds medium. */
__kernel void rs_brick_occupancy(__global const uchar* occ, __global uchar* bricks, rs_init_params p)
{
  const int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  const int4 cd = rs_cell_dims(rs_padded_dims(p.volume.dims, p.volume.pad));
  const int4 bd = rs_brick_dims(cd);
  if (i >= bd.x || j >= bd.y || k >= bd.z)
  {
    return;
  }
  uchar m = 0;
  for (int c = k * RS_BRICK; c < min((k + 1) * RS_BRICK, cd.z); ++c)
  {
    for (int b = j * RS_BRICK; b < min((j + 1) * RS_BRICK, cd.y); ++b)
    {
      for (int a = i * RS_BRICK; a < min((i + 1) * RS_BRICK, cd.x); ++a)
      {
        m |= occ[rs_lin(a, b, c, cd)] & RS_CELL_MEDIUM;
      }
    }
  }
  bricks[rs_lin(i, j, k, bd)] = m;
}
