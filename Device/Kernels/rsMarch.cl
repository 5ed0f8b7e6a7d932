/*
 * Marching pass (Bernabei et al. 2012, Sec. III-B, Fig. 4) and the transfer of
 * the ray history into the irradiance volume. The view pass (Sec. III-D,
 * rsView.cl) marches camera rays with the same ray step (rsCommon.cl).
 *
 * One work item per light ray. Positions x are in voxel units h (the smallest
 * grid spacing), measured from the first point of the padded grid; the padded
 * grid holds grad_n = (dn/dx, dn/dy, dn/dz, n) of the Gaussian-smoothed index.
 * The material grid (sigma_s, sigma_a per RGB channel, per unit h) sits `pad`
 * points inside it; outside the material grid the medium is vacuum.
 *
 * Ray equation. With arc length s and v = n dx/ds (so |v| = n), the eikonal
 * equation d/ds (n dx/ds) = grad n becomes the first-order system
 *   dx/ds = v / n,    dv/ds = grad n,
 * integrated with a fixed step delta (paper Eq. 2-3) by the leapfrog step
 * rs_ray_step (second order, one gradient sample per step, like the paper's
 * explicit Euler step, which was first order):
 *   x_m = x + (delta/2) v/|v|,  v += delta grad n(x_m),  x += delta/2 (v/|v| + old v/|v|).
 * v is scaled by n so that x advances by the arc length delta per step and v
 * changes by the plain gradient; in a layered medium the component of v across
 * grad n (= n cos theta, Snell's invariant) is then conserved exactly. The
 * exact equation also keeps |v| = n; a discrete step lets |v| drift through
 * steep index changes (a ray crossing a smoothed interface then leaves in a
 * wrong direction), so after each step v is rescaled to the index at the new
 * point, to first order n(x_m) + grad n . (x - x_m).
 *
 * Attenuation. sigma_t = sigma_s + sigma_a is taken constant on each piece of
 * a step inside one voxel (sampled trilinearly at the piece midpoint), and the
 * Beer-Lambert decay over the piece is exact: a piece of length l carrying
 * power P has transmittance T = exp(-sigma_t l) and a power-weighted path
 *   w P = P (1 - exp(-sigma_t l)) / sigma_t        (track-length estimator),
 * of which sigma_s w P is scattered (the diffusion source) and sigma_a w P is
 * absorbed. The fluence of a voxel is its summed w P divided by its volume.
 *
 * Voxels. The voxel of material point j is its dual cell [j - 1/2, j + 1/2]^3
 * clipped to the points' bounds; each step is split where it crosses a dual
 * cell face so every piece lands in the right voxel.
 *
 * Ray history. Each ray writes one entry per voxel visit (voxel index, w P,
 * sigma_s w P) into its history; a launch ends a ray's chunk after RS_K entries
 * (k = RayHistoryLength), and rs_transfer accumulates the entries into the
 * volume with 64-bit fixed-point integer atomics: integer addition is
 * associative, so the sum does not depend on the order of the work items.
 *
 * Russian roulette. When a ray's strongest channel falls under RS_ROULETTE of
 * its initial power it survives with probability q = P / (RS_ROULETTE P0) and
 * is then divided by q (unbiased); the power gained or lost is tallied.
 *
 * Compile-time constants (-D): RS_K, RS_HCAP (history capacity per ray),
 * RS_STEP (delta in h), RS_ROULETTE, RS_BRICK, RS_MAX_PIECES. The grid and the
 * step limit per ray are arguments (rs_march_params) so that the program does
 * not depend on the grid.
 */

#ifndef RS_K
#define RS_K 16
#endif
#ifndef RS_HCAP
#define RS_HCAP (RS_K + RS_MAX_PIECES + 1)
#endif
#ifndef RS_ROULETTE
#define RS_ROULETTE 1e-4f
#endif
/* Fixed-point units per unit of sqrt(normalised power) of the plane map's
 * fourth channel (the host's RootScale). */
#ifndef RS_ROOT_SCALE
#define RS_ROOT_SCALE 281474976710656.0f
#endif

/* PCG-style generator, one 32-bit state per ray. */
static inline float rs_uniform(uint* state)
{
  *state = *state * 747796405u + 2891336453u;
  uint w = ((*state >> ((*state >> 28u) + 4u)) ^ *state) * 277803737u;
  w = (w >> 22u) ^ w;
  return (float)(w >> 8) * (1.0f / 16777216.0f);
}

#ifdef cl_khr_int64_base_atomics
#pragma OPENCL EXTENSION cl_khr_int64_base_atomics : enable
static inline void rs_add_fixed(__global ulong* acc, float value, float scale)
{
  const ulong q = convert_ulong_sat_rte(value * scale);
  if (q)
  {
    atom_add((volatile __global ulong*)acc, q);
  }
}
#else
/* 64-bit add from two 32-bit atomics (little-endian words): exact, and the
 * carries make the total independent of the order of the additions. */
static inline void rs_add_fixed(__global ulong* acc, float value, float scale)
{
  const ulong q = convert_ulong_sat_rte(value * scale);
  if (q)
  {
    volatile __global uint* w = (volatile __global uint*)acc;
    const uint lo = (uint)q;
    uint hi = (uint)(q >> 32);
    const uint old = atomic_add(w, lo);
    if (old + lo < old)
    {
      hi += 1u;
    }
    if (hi)
    {
      atomic_add(w + 1, hi);
    }
  }
}
#endif


/* Ground plane (view pass, Sec. III-D): a ray leaving the padded box continues
 * straight; where it reaches the plane from its front side its power is
 * splatted bilinearly into the plane's irradiance map (texel centres at
 * (a + 1/2) texel along U, V from the map's corner), in fixed point, 4 ulong
 * per texel: the 3 channels and the hits' square roots. plane_o.w
 * > 0 enables it; plane_map = (corner along U, corner along V, texel, 0), all
 * in h units. */
static inline void rs_plane_deposit(float3 x, float3 d, float3 P, __global ulong* plane_acc,
  float4 plane_o, float4 plane_n, float4 plane_u, float4 plane_v, float4 plane_map,
  int2 plane_dims, float scale)
{
  const float dn = dot(d, plane_n.xyz);
  if (plane_o.w <= 0.0f || dn >= 0.0f)
  {
    return; /* no plane, or moving away from its front side */
  }
  const float t = dot(plane_o.xyz - x, plane_n.xyz) / dn;
  if (!(t > 0.0f))
  {
    return;
  }
  const float3 rel = x + t * d - plane_o.xyz;
  const float a = (dot(rel, plane_u.xyz) - plane_map.x) / plane_map.z - 0.5f;
  const float b = (dot(rel, plane_v.xyz) - plane_map.y) / plane_map.z - 0.5f;
  if (!(a > -1.0f && b > -1.0f && a < (float)plane_dims.x && b < (float)plane_dims.y))
  {
    return; /* off the map */
  }
  const int a0 = (int)floor(a), b0 = (int)floor(b);
  const float ta = a - (float)a0, tb = b - (float)b0;
  for (int k = 0; k < 4; ++k)
  {
    const int ia = a0 + (k & 1), ib = b0 + (k >> 1);
    if (ia < 0 || ib < 0 || ia >= plane_dims.x || ib >= plane_dims.y)
    {
      continue;
    }
    const float w = ((k & 1) ? ta : 1.0f - ta) * ((k >> 1) ? tb : 1.0f - tb);
    __global ulong* acc = plane_acc + 4 * ((size_t)ia + (size_t)plane_dims.x * ib);
    rs_add_fixed(acc, w * P.x, scale);
    rs_add_fixed(acc + 1, w * P.y, scale);
    rs_add_fixed(acc + 2, w * P.z, scale);
    /* The hits' square roots, for the map's noise filter (rsPlaneFilter.h). */
    rs_add_fixed(acc + 3, sqrt(w * (P.x + P.y + P.z) * (1.0f / 3.0f)), RS_ROOT_SCALE);
  }
}

/* The pending history entry of a ray: one voxel visit being accumulated. */
typedef struct
{
  int voxel;
  float3 phi; /* power-weighted path, w P */
  float3 sc;  /* scattered power, sigma_s w P */
} rs_entry;

/* A history slot is two uint4: the path's bits and the voxel index, the
 * scattered power's bits. Integers, so that no float operation (a flush of
 * denormals to zero) can touch the index, which as a float's bit pattern is
 * a denormal below 2^23. */
static inline void rs_flush(rs_entry* e, __global uint4* hist, int* nent)
{
  if (e->voxel >= 0)
  {
    hist[2 * (*nent)] = (uint4)(as_uint3(e->phi), (uint)e->voxel);
    hist[2 * (*nent) + 1] = (uint4)(as_uint3(e->sc), 0u);
    ++(*nent);
  }
  e->voxel = -1;
  e->phi = (float3)(0.0f);
  e->sc = (float3)(0.0f);
}

/* Deposits along the straight segment x -> x1 of a ray with power P, within
 * [t0, t1] of it (the part inside the material box), piece by piece between
 * the dual-cell faces: Beer-Lambert per piece, the absorbed and scattered
 * tallies, and the history entry of each flagged voxel visited. */
static inline void rs_deposit_pieces(float3 x, float3 x1, float t0, float t1, float3 inv_s, int pad,
  int4 dims, int4 pd, __global const float4* sigma_s, __global const float4* sigma_a,
  __global const uchar* flag, float3* P, float3* absorbed, float3* scattered, rs_entry* e,
  __global uint4* hist, int* nent)
{
  const float3 idx_hi = convert_float3(dims.xyz) - 1.0f;
  const float L = length(x1 - x);
  const float3 ua = x * inv_s - (float)pad;
  const float3 du = x1 * inv_s - (float)pad - ua;
  const float3 sgn = sign(du);
  float t = t0;
  for (int piece = 0; piece < RS_MAX_PIECES && t < t1; ++piece)
  {
    /* Voxel (dual cell) holding the start of this piece (nudged past the
     * face just crossed, as in rs_piece_end). */
    const float3 base = ua + du * t;
    const float3 p = base + sgn * (1e-5f + 5e-7f * fabs(base));
    const int3 j = convert_int3(clamp(floor(p + 0.5f), (float3)(0.0f), idx_hi));
    /* never reached for |dx| <= 2 delta; the last piece keeps all path */
    float tn, l;
    float3 um;
    rs_piece(ua, du, t, t1, L, 0.5f, piece == RS_MAX_PIECES - 1, &tn, &l, &um);
    if (l > 0.0f)
    {
      const float3 ss = rs_trilinear(sigma_s, um, dims).xyz;
      const float3 sa = rs_trilinear(sigma_a, um, dims).xyz;
      const float3 st = ss + sa;
      const float3 T = exp(-st * l);
      const float3 wP = rs_piece_path(st, l, T) * *P;
      *absorbed += sa * wP;
      *scattered += ss * wP;
      const int vox = rs_lin3(j, dims);
      if (flag[rs_lin3(j + pad, pd)])
      {
        if (vox != e->voxel)
        {
          rs_flush(e, hist, nent);
          e->voxel = vox;
        }
        e->phi += wP;
        e->sc += ss * wP;
      }
      *P *= T;
    }
    t = tn;
  }
}

/* A new ray: |v| = n at the start (the light may sit inside a refractive
 * medium). A ray launched on the padded box behind a ground plane that cuts
 * the box, heading away from its front, came through the plane: it ended on
 * the plane outside the box, where the view pass adds the lights'
 * unobstructed irradiance (rs_plane_direct), so it is dropped here. */
static inline void rs_start_ray(float3 x, float3* v, float3* P, uint4* meta, rs_plane_map plane,
  __global const float4* grad_n, float3 inv_s, int4 pd)
{
  *v = normalize(*v) * rs_trilinear(grad_n, x * inv_s, pd).w;
  meta->w &= ~RS_FLAG_INIT_V;
  if (plane.origin.w > 0.0f && dot(x - plane.origin.xyz, plane.normal.xyz) <= 0.0f &&
    dot(normalize(*v), plane.normal.xyz) < 0.0f)
  {
    *P = (float3)(0.0f);
    meta->y = RS_ESCAPED;
  }
}

/* Russian roulette on a weak ray: below RS_ROULETTE of its initial power P0
 * it survives with probability q, its power divided by q, or ends (killed). */
static inline void rs_roulette(float3* P, float P0, uint* rng, float3* roulette, uint4* meta)
{
  const float pm = fmax(P->x, fmax(P->y, P->z));
  if (pm < RS_ROULETTE * P0)
  {
    const float q = pm / (RS_ROULETTE * P0);
    if (q > 0.0f && rs_uniform(rng) < q)
    {
      *roulette += *P * (1.0f / q - 1.0f);
      *P *= 1.0f / q;
    }
    else
    {
      *roulette -= *P;
      *P = (float3)(0.0f);
      meta->y = RS_KILLED;
    }
  }
}

__kernel void rs_march(__global float4* ray_x, __global float4* ray_v, __global float4* ray_P,
  __global uint4* ray_meta, __global float4* tally_absorbed, __global float4* tally_scattered,
  __global float4* tally_escaped, __global float4* tally_entered, __global float4* tally_roulette,
  __global uint4* history, __global int* hist_count, __global const float4* fields,
  __global const float4* grad_n, __global const uchar* flag,
  __global const uchar* cell_occ, __global const uchar* brick_occ, __global int* alive_count,
  __global float4* path_out, __global ulong* plane_acc, rs_march_params params)
{
  const int r = get_global_id(0);
  if (r >= params.num_rays)
  {
    return;
  }
  const int4 dims = params.volume.dims;
  __global const float4* sigma_s = rs_field(fields, RS_FIELD_SIGMA_S, dims);
  __global const float4* sigma_a = rs_field(fields, RS_FIELD_SIGMA_A, dims);
  const int pad = params.volume.pad;
  const float4 spacing = params.volume.spacing;
  const int max_steps = params.volume.max_steps;
  const int path_max = params.path_max;
  const rs_plane_map plane = params.plane;
  const int4 pd = rs_padded_dims(dims, pad);
  const int4 cd = rs_cell_dims(pd);
  const int4 bd = rs_brick_dims(cd);
  const float3 s = spacing.xyz;
  const float3 inv_s = (float3)(1.0f) / s;
  /* Padded box and material box, in x units. */
  const float3 pad_lo = (float3)(0.0f);
  const float3 pad_hi = convert_float3(cd.xyz) * s;
  const float3 mat_lo = (float3)((float)pad) * s;
  const float3 mat_hi = (convert_float3(dims.xyz) + (float)(pad - 1)) * s;

  uint4 meta = ray_meta[r]; /* x: rng state, y: status, z: steps, w: flags */
  uint rng = meta.x;
  __global uint4* hist = history + (size_t)r * RS_HCAP * 2;
  int nent = 0;
  if (meta.y != RS_ALIVE)
  {
    hist_count[r] = 0;
    return;
  }

  float3 x = ray_x[r].xyz;
  float3 v = ray_v[r].xyz;
  float4 P4 = ray_P[r];
  float3 P = P4.xyz;
  const float P0 = P4.w;
  float3 absorbed = tally_absorbed[r].xyz;
  float3 scattered = tally_scattered[r].xyz;
  float3 escaped = tally_escaped[r].xyz;
  float3 entered = tally_entered[r].xyz;
  float3 roulette = tally_roulette[r].xyz;

  if (meta.w & RS_FLAG_INIT_V)
  {
    rs_start_ray(x, &v, &P, &meta, plane, grad_n, inv_s, pd);
  }

  rs_entry e;
  e.voxel = -1;
  e.phi = (float3)(0.0f);
  e.sc = (float3)(0.0f);

  while (meta.y == RS_ALIVE && nent < RS_K)
  {
    if (meta.z >= (uint)max_steps)
    {
      meta.y = RS_CAPPED; /* its power stays "in flight" */
      break;
    }
    const float3 up = x * inv_s; /* padded index coordinates */
    /* Rays start on the padded box's faces; the tolerance keeps float rounding
     * of a start on a far face (e.g. with anisotropic spacing) inside. */
    if (up.x < -1e-3f || up.y < -1e-3f || up.z < -1e-3f || up.x > (float)cd.x + 1e-3f ||
      up.y > (float)cd.y + 1e-3f || up.z > (float)cd.z + 1e-3f)
    {
      if (meta.w & RS_FLAG_ENTERED)
      {
        escaped += P; /* rays that never entered the medium's bounds are not tallied */
      }
      rs_plane_deposit(x, normalize(v), P, plane_acc, plane.origin, plane.normal, plane.u,
        plane.v, plane.map, plane.dims, plane.scale);
      P = (float3)(0.0f);
      meta.y = RS_ESCAPED;
      break;
    }
    const int3 c = clamp(convert_int3(floor(up)), (int3)(0), cd.xyz - 1);
    const float3 dir = normalize(v);
    float3 x1;
    int bend = 0;
    uchar cell;
    const int empty = rs_skip_empty(x, dir, c, cd, bd, s, brick_occ, cell_occ, &x1, &cell);
    if (!empty)
    {
      /* One step of the ray equation (Eq. 2-3, second order); |x1 - x| <=
       * delta bounds the pieces per step (RS_MAX_PIECES). */
      x1 = rs_step(x, &v, cell, grad_n, inv_s, pd);
      bend = 1;
      meta.z += 1u;
    }

    /* A ground plane inside the padded box ends the segment where it
     * crosses the plane's front side. */
    float tcut = 1.0f;
    const int cut = rs_plane_cut(x, x1, plane.origin, plane.normal.xyz, &tcut);

    /* Deposit along the straight segment x -> x1 inside the material box. */
    float t0, t1;
    if (rs_clip(x, x1, mat_lo, mat_hi, &t0, &t1) && t0 < tcut)
    {
      if (!(meta.w & RS_FLAG_ENTERED))
      {
        meta.w |= RS_FLAG_ENTERED;
        entered += P;
      }
      /* An empty cell or brick has sigma_s = sigma_a = 0 at all its corners
       * and no flagged voxel (the flags are dilated from the medium), so its
       * pieces would deposit exactly nothing: they are not sampled. */
      if (!empty)
      {
        rs_deposit_pieces(x, x1, t0, fmin(t1, tcut), inv_s, pad, dims, pd, sigma_s, sigma_a, flag,
          &P, &absorbed, &scattered, &e, hist, &nent);
      }
    }
    if (cut)
    {
      /* The rest lands on the plane, as for a ray that leaves the box. */
      escaped += (meta.w & RS_FLAG_ENTERED) ? P : (float3)(0.0f);
      rs_plane_deposit(x, normalize(x1 - x), P, plane_acc, plane.origin, plane.normal, plane.u,
        plane.v, plane.map, plane.dims, plane.scale);
      P = (float3)(0.0f);
      meta.y = RS_ESCAPED;
      x = x + tcut * (x1 - x);
      break;
    }

    if (bend)
    {
      if (path_max > 0 && meta.z <= (uint)path_max)
      {
        path_out[(size_t)r * path_max + meta.z - 1u] = (float4)(x1, 1.0f);
      }
      rs_roulette(&P, P0, &rng, &roulette, &meta);
    }
    x = x1;
  }
  rs_flush(&e, hist, &nent);

  meta.x = rng;
  ray_meta[r] = meta;
  ray_x[r] = (float4)(x, 0.0f);
  ray_v[r] = (float4)(v, 0.0f);
  ray_P[r] = (float4)(P, P0);
  tally_absorbed[r] = (float4)(absorbed, 0.0f);
  tally_scattered[r] = (float4)(scattered, 0.0f);
  tally_escaped[r] = (float4)(escaped, 0.0f);
  tally_entered[r] = (float4)(entered, 0.0f);
  tally_roulette[r] = (float4)(roulette, 0.0f);
  hist_count[r] = nent;
  if (meta.y == RS_ALIVE)
  {
    atomic_inc(alive_count);
  }
}


/* Transfer: one work item per history slot; fixed point with `scale` units per
 * unit of (normalised) power times h. acc_* hold 3 channels per voxel. */
__kernel void rs_transfer(__global const uint4* history, __global const int* hist_count,
  __global ulong* acc_phi, __global ulong* acc_sc, rs_transfer_params tp)
{
  const int num_rays = tp.num_rays;
  const float scale = tp.scale;
  const int with_scatter = tp.with_scatter;
  const size_t gid = get_global_id(0);
  const int r = (int)(gid / RS_HCAP);
  const int slot = (int)(gid - (size_t)r * RS_HCAP);
  if (r >= num_rays || slot >= hist_count[r])
  {
    return;
  }
  const uint4 a = history[2 * gid];
  const uint4 b = history[2 * gid + 1];
  const size_t vox = (size_t)a.w;
  rs_add_fixed(acc_phi + 3 * vox, as_float(a.x), scale);
  rs_add_fixed(acc_phi + 3 * vox + 1, as_float(a.y), scale);
  rs_add_fixed(acc_phi + 3 * vox + 2, as_float(a.z), scale);
  if (with_scatter)
  {
    rs_add_fixed(acc_sc + 3 * vox, as_float(b.x), scale);
    rs_add_fixed(acc_sc + 3 * vox + 1, as_float(b.y), scale);
    rs_add_fixed(acc_sc + 3 * vox + 2, as_float(b.z), scale);
  }
}
