/*
 * The prelude of every program (after rsDeviceTypes.h): the compile-time
 * constants' defaults, indexing of the point, cell and brick grids, the
 * padded grid's dimensions, trilinear sampling, the ray step of the ray
 * equation, and the clipping of a step into straight pieces, shared by the
 * light rays (rsMarch.cl) and the camera rays (rsView.cl).
 *
 * Compile-time constants (-D): RS_BRICK (cells per brick edge), RS_STEP
 * (delta in h), RS_MAX_PIECES (pieces a step is cut into at most),
 * RS_ALWAYS_BEND (test only, rs_step).
 */

#ifndef RS_BRICK
#define RS_BRICK 4
#endif
#ifndef RS_STEP
#define RS_STEP 0.5f
#endif
#ifndef RS_MAX_PIECES
#define RS_MAX_PIECES 8
#endif

#ifdef RS_INJECT_BUILD_ERROR
#error "build failure injected by RS_INJECT_BUILD_ERROR (test only)"
#endif

/* Skips past a face when leaving a cell or brick, in h units. */
#define RS_SKIP_EPS 1e-3f

/* Bits of a cell's occupancy (rs_cell_occupancy): light interacts with the
 * medium in it; a ray step that starts in it may sample an index gradient
 * (grad n != 0 or n != 1 within a step's reach of its corners). */
#define RS_CELL_MEDIUM 1
#define RS_CELL_BENDS 2

/* Linear index of point (i, j, k) of a grid of d.xyz points, x fastest. */
static inline int rs_lin(int i, int j, int k, int4 d)
{
  return i + d.x * (j + d.y * k);
}

/* Points of the padded grid: the material grid with `pad` vacuum points on each side. */
static inline int4 rs_padded_dims(int4 dims, int pad)
{
  return (int4)(dims.x + 2 * pad, dims.y + 2 * pad, dims.z + 2 * pad, 0);
}

/* Cells of a grid of pd.xyz points. */
static inline int4 rs_cell_dims(int4 pd)
{
  return (int4)(pd.x - 1, pd.y - 1, pd.z - 1, 0);
}

/* Bricks of RS_BRICK^3 cells covering a grid of cd.xyz cells. */
static inline int4 rs_brick_dims(int4 cd)
{
  return (int4)((cd.x + RS_BRICK - 1) / RS_BRICK, (cd.y + RS_BRICK - 1) / RS_BRICK,
    (cd.z + RS_BRICK - 1) / RS_BRICK, 0);
}


static inline int rs_lin3(int3 i, int4 d)
{
  return i.x + d.x * (i.y + d.y * i.z);
}

/* Trilinear interpolation of a float4 point field at index coordinates u. */
/* The plane of a material field in the buffer of material fields: one
 * float4 per material point (dims) per field, planes in the order of the
 * RS_FIELD_<NAME> defines (rs::MaterialFieldPlane, generated from
 * rs::MaterialFields by the program cache). */
static inline __global const float4* rs_field(__global const float4* fields, int plane, int4 dims)
{
  return fields + (size_t)plane * (size_t)dims.x * (size_t)dims.y * (size_t)dims.z;
}

static inline float4 rs_trilinear(__global const float4* f, float3 u, int4 d)
{
  const float3 hi = (float3)((float)(d.x - 1), (float)(d.y - 1), (float)(d.z - 1));
  u = clamp(u, (float3)(0.0f), hi);
  int3 i0 = convert_int3(floor(u));
  i0 = min(i0, (int3)(d.x - 2, d.y - 2, d.z - 2));
  const float3 t = u - convert_float3(i0);
  const int sx = 1, sy = d.x, sz = d.x * d.y;
  const int b = rs_lin3(i0, d);
  const float4 c00 = mix(f[b], f[b + sx], t.x);
  const float4 c10 = mix(f[b + sy], f[b + sy + sx], t.x);
  const float4 c01 = mix(f[b + sz], f[b + sz + sx], t.x);
  const float4 c11 = mix(f[b + sz + sy], f[b + sz + sy + sx], t.x);
  return mix(mix(c00, c10, t.y), mix(c01, c11, t.y), t.z);
}

/* One step delta of the ray equation dx/ds = v / n, dv/ds = grad n, second
 * order: drift half a step along the direction, kick v with the gradient at
 * that midpoint, drift the other half along the new direction (leapfrog in arc
 * length; the system is separable, dx/ds depending on v only and dv/ds on x
 * only). One gradient sample per step, as the explicit Euler step of the
 * paper's Eq. 2-3, which is first order: it bends rays too little, a 5% energy
 * error in the graded-index validation scenes, halving with the step. |v| is
 * set to n at the new point, to first order n(x_m) + grad n . (x1 - x_m). */
static inline float3 rs_ray_step(float3 x, float3* v, __global const float4* grad_n, float3 inv_s, int4 pd)
{
  const float3 xm = x + (0.5f * RS_STEP) * normalize(*v);
  const float4 g = rs_trilinear(grad_n, xm * inv_s, pd);
  const float3 d1 = normalize(*v + RS_STEP * g.xyz);
  const float3 x1 = xm + (0.5f * RS_STEP) * d1;
  *v = d1 * (g.w + dot(g.xyz, x1 - xm));
  return x1;
}

/* rs_ray_step where the gradient it would sample is exactly (0, 0, 0, 1)
 * (no RS_CELL_BENDS): the same arithmetic with g = (0, 0, 0, 1), without the
 * gather, so the same x1 and v to the last bit. */
static inline float3 rs_straight_step(float3 x, float3* v)
{
  const float3 d = normalize(*v);
  const float3 xm = x + (0.5f * RS_STEP) * d;
  const float3 x1 = xm + (0.5f * RS_STEP) * d;
  *v = d;
  return x1;
}

/* One ray step from x in a cell with occupancy bits `cell` (RS_ALWAYS_BEND,
 * test only: every step samples the gradient). */
#ifndef RS_ALWAYS_BEND
#define RS_ALWAYS_BEND 0
#endif
static inline float3 rs_step(float3 x, float3* v, uchar cell, __global const float4* grad_n, float3 inv_s, int4 pd)
{
  return (RS_ALWAYS_BEND || (cell & RS_CELL_BENDS)) ? rs_ray_step(x, v, grad_n, inv_s, pd)
                                                    : rs_straight_step(x, v);
}

/* Parameter t in [0, 1] where x + t d leaves the box [lo, hi]. */
static inline float rs_exit_t(float3 x, float3 d, float3 lo, float3 hi)
{
  float t = FLT_MAX;
  if (d.x > 0.0f) t = fmin(t, (hi.x - x.x) / d.x);
  if (d.x < 0.0f) t = fmin(t, (lo.x - x.x) / d.x);
  if (d.y > 0.0f) t = fmin(t, (hi.y - x.y) / d.y);
  if (d.y < 0.0f) t = fmin(t, (lo.y - x.y) / d.y);
  if (d.z > 0.0f) t = fmin(t, (hi.z - x.z) / d.z);
  if (d.z < 0.0f) t = fmin(t, (lo.z - x.z) / d.z);
  return fmax(t, 0.0f);
}

/* Slab method: narrows [s0, s1] to the parameters t where a + t d lies in
 * the box [lo, hi]; 0 when that is empty (the outputs are then not set). */
static inline int rs_slab_range(
  float3 a, float3 d, float3 lo, float3 hi, float s0, float s1, float* t0, float* t1)
{
  for (int c = 0; c < 3; ++c)
  {
    const float ac = c == 0 ? a.x : (c == 1 ? a.y : a.z);
    const float dc = c == 0 ? d.x : (c == 1 ? d.y : d.z);
    const float lc = c == 0 ? lo.x : (c == 1 ? lo.y : lo.z);
    const float hc = c == 0 ? hi.x : (c == 1 ? hi.y : hi.z);
    if (dc == 0.0f)
    {
      if (ac < lc || ac > hc)
      {
        return 0;
      }
    }
    else
    {
      float ta = (lc - ac) / dc, tb = (hc - ac) / dc;
      if (ta > tb)
      {
        const float tmp = ta;
        ta = tb;
        tb = tmp;
      }
      s0 = fmax(s0, ta);
      s1 = fmin(s1, tb);
    }
  }
  *t0 = s0;
  *t1 = s1;
  return s0 < s1;
}

/* Clips the segment a + t (b - a), t in [0, 1], to the box [lo, hi]. */
/* Whether the segment a -> b crosses a ground plane (origin o, o.w > 0: on;
 * normal n) from its front side to its back, and where (*t in (0, 1]). The
 * plane is opaque: a ray that reaches it inside the padded box stops there. */
static inline int rs_plane_cut(float3 a, float3 b, float4 o, float3 n, float* t)
{
  if (o.w <= 0.0f)
  {
    return 0;
  }
  const float ha = dot(a - o.xyz, n), hb = dot(b - o.xyz, n);
  if (!(ha > 0.0f && hb <= 0.0f))
  {
    return 0;
  }
  *t = ha / (ha - hb);
  return 1;
}

static inline int rs_clip(float3 a, float3 b, float3 lo, float3 hi, float* t0, float* t1)
{
  return rs_slab_range(a, b - a, lo, hi, 0.0f, 1.0f, t0, t1);
}

/* End of the piece of a march segment u(t) = ua + du t (voxel units, t up
 * to t1) that starts at t: the first crossing of a plane u = k + offset
 * (integer k) after it. offset 0.5: the faces of the points' dual cells (the
 * light rays' deposit voxels); 0: the grid planes, between which the
 * trilinear fields are smooth (the view rays). The start is nudged past the
 * plane just crossed, by more than the float spacing. */
static inline float rs_piece_end(float3 ua, float3 du, float t, float t1, float offset)
{
  const float3 base = ua + du * t;
  const float3 p = base + sign(du) * (1e-5f + 5e-7f * fabs(base)) + offset;
  float tn = t1;
  if (du.x != 0.0f) tn = fmin(tn, ((du.x > 0.0f ? floor(p.x) + 1.0f : ceil(p.x) - 1.0f) - offset - ua.x) / du.x);
  if (du.y != 0.0f) tn = fmin(tn, ((du.y > 0.0f ? floor(p.y) + 1.0f : ceil(p.y) - 1.0f) - offset - ua.y) / du.y);
  if (du.z != 0.0f) tn = fmin(tn, ((du.z > 0.0f ? floor(p.z) + 1.0f : ceil(p.z) - 1.0f) - offset - ua.z) / du.z);
  return fmax(tn, t);
}

/* The piece of the march segment u(t) = ua + du t (length L in h) that
 * starts at t: its end *tn (rs_piece_end; the last piece a step may have
 * keeps the rest of it, up to t1), its length *l and its midpoint *um. */
static inline void rs_piece(float3 ua, float3 du, float t, float t1, float L, float offset, int last,
  float* tn, float* l, float3* um)
{
  *tn = last ? t1 : rs_piece_end(ua, du, t, t1, offset);
  *l = (*tn - t) * L;
  *um = ua + du * (0.5f * (t + *tn));
}

/* Path weight of a piece of length l with constant sigma_t and
 * transmittance T = exp(-sigma_t l): w = int_0^l exp(-sigma_t s) ds, with its
 * series for small optical depth. */
static inline float3 rs_piece_path(float3 st, float l, float3 T)
{
  const float3 tau = st * l;
  float3 w;
  w.x = tau.x > 1e-3f ? (1.0f - T.x) / st.x : l * (1.0f - 0.5f * tau.x);
  w.y = tau.y > 1e-3f ? (1.0f - T.y) / st.y : l * (1.0f - 0.5f * tau.y);
  w.z = tau.z > 1e-3f ? (1.0f - T.z) / st.z : l * (1.0f - 0.5f * tau.z);
  return w;
}

/* Empty-space skipping: in an empty brick, or an empty cell of an occupied
 * brick (c: the cell of x; cd, bd: cell and brick counts; s: spacing), sets x1
 * to where the straight ray along dir leaves it, just past the face, and
 * returns 1; returns 0 in an occupied cell, with its occupancy bits in *cell. */
static inline int rs_skip_empty(float3 x, float3 dir, int3 c, int4 cd, int4 bd, float3 s,
  __global const uchar* brick_occ, __global const uchar* cell_occ, float3* x1, uchar* cell)
{
  const int3 b = c / RS_BRICK;
  *cell = 0;
  if (!brick_occ[rs_lin3(b, bd)])
  {
    /* Empty brick: straight line, nothing to interact with. */
    const float3 lo = convert_float3(b * RS_BRICK) * s;
    const float3 hi = convert_float3(min((b + 1) * RS_BRICK, cd.xyz)) * s;
    *x1 = x + (rs_exit_t(x, dir, lo, hi) + RS_SKIP_EPS) * dir;
    return 1;
  }
  const uchar occ = cell_occ[rs_lin3(c, cd)];
  if (!(occ & RS_CELL_MEDIUM))
  {
    /* Empty cell inside an occupied brick. */
    const float3 lo = convert_float3(c) * s;
    const float3 hi = convert_float3(c + 1) * s;
    *x1 = x + (rs_exit_t(x, dir, lo, hi) + RS_SKIP_EPS) * dir;
    return 1;
  }
  *cell = occ;
  return 0;
}
