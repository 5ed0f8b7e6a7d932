/*
 * Marching pass (Bernabei et al. 2012, Sec. III-B, Fig. 4), the transfer of
 * the ray history into the irradiance volume, and the view pass (Sec. III-D,
 * rs_view at the end), which marches camera rays with the same ray equation.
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
 * RS_STEP (delta in h), RS_ROULETTE, RS_BRICK, RS_MAX_PIECES. The step limit per
 * ray, max_steps, is an argument so that the program does not depend on the grid.
 */

#ifndef RS_K
#define RS_K 16
#endif
#ifndef RS_MAX_PIECES
#define RS_MAX_PIECES 8
#endif
#ifndef RS_HCAP
#define RS_HCAP (RS_K + RS_MAX_PIECES + 1)
#endif
#ifndef RS_STEP
#define RS_STEP 0.5f
#endif
#ifndef RS_ROULETTE
#define RS_ROULETTE 1e-4f
#endif
#ifndef RS_BRICK
#define RS_BRICK 4
#endif

#ifdef RS_INJECT_BUILD_ERROR
#error "build failure injected by RS_INJECT_BUILD_ERROR (test only)"
#endif

#define RS_ALIVE 0u
#define RS_ESCAPED 1u
#define RS_KILLED 2u
#define RS_CAPPED 3u

#define RS_FLAG_ENTERED 1u
#define RS_FLAG_INIT_V 2u /* v holds a unit direction: scale it by n at x */

/* Skips past a face when leaving a cell or brick, in h units. */
#define RS_SKIP_EPS 1e-3f

inline int rs_lin3(int3 i, int4 d)
{
  return i.x + d.x * (i.y + d.y * i.z);
}

/* Trilinear interpolation of a float4 point field at index coordinates u. */
inline float4 rs_trilinear(__global const float4* f, float3 u, int4 d)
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

/* PCG-style generator, one 32-bit state per ray. */
/* One step delta of the ray equation dx/ds = v / n, dv/ds = grad n, second
 * order: drift half a step along the direction, kick v with the gradient at
 * that midpoint, drift the other half along the new direction (leapfrog in arc
 * length; the system is separable, dx/ds depending on v only and dv/ds on x
 * only). One gradient sample per step, like the explicit Euler step of paper
 * Eq. 2-3 that it replaces (first order: it bent rays too little, a 5% energy
 * error in the graded-index validation scenes, halving with the step). |v| is
 * set to n at the new point, to first order n(x_m) + grad n . (x1 - x_m). */
inline float3 rs_ray_step(float3 x, float3* v, __global const float4* grad_n, float3 inv_s, int4 pd)
{
  const float3 xm = x + (0.5f * RS_STEP) * normalize(*v);
  const float4 g = rs_trilinear(grad_n, xm * inv_s, pd);
  const float3 d1 = normalize(*v + RS_STEP * g.xyz);
  const float3 x1 = xm + (0.5f * RS_STEP) * d1;
  *v = d1 * (g.w + dot(g.xyz, x1 - xm));
  return x1;
}

inline float rs_uniform(uint* state)
{
  *state = *state * 747796405u + 2891336453u;
  uint w = ((*state >> ((*state >> 28u) + 4u)) ^ *state) * 277803737u;
  w = (w >> 22u) ^ w;
  return (float)(w >> 8) * (1.0f / 16777216.0f);
}

/* Parameter t in [0, 1] where x + t d leaves the box [lo, hi]. */
inline float rs_exit_t(float3 x, float3 d, float3 lo, float3 hi)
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

/* Clips the segment a + t (b - a), t in [0, 1], to the box [lo, hi]. */
inline int rs_clip(float3 a, float3 b, float3 lo, float3 hi, float* t0, float* t1)
{
  float s0 = 0.0f, s1 = 1.0f;
  const float3 d = b - a;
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

/* End of the piece of a march segment u(t) = ua + du t (voxel units, t up
 * to t1) that starts at t: the first crossing of a plane u = k + offset
 * (integer k) after it. offset 0.5: the faces of the points' dual cells (the
 * light rays' deposit voxels); 0: the grid planes, between which the
 * trilinear fields are smooth (the view rays). The start is nudged past the
 * plane just crossed, by more than the float spacing. */
inline float rs_piece_end(float3 ua, float3 du, float t, float t1, float offset)
{
  const float3 base = ua + du * t;
  const float3 p = base + sign(du) * (1e-5f + 5e-7f * fabs(base)) + offset;
  float tn = t1;
  if (du.x != 0.0f) tn = fmin(tn, ((du.x > 0.0f ? floor(p.x) + 1.0f : ceil(p.x) - 1.0f) - offset - ua.x) / du.x);
  if (du.y != 0.0f) tn = fmin(tn, ((du.y > 0.0f ? floor(p.y) + 1.0f : ceil(p.y) - 1.0f) - offset - ua.y) / du.y);
  if (du.z != 0.0f) tn = fmin(tn, ((du.z > 0.0f ? floor(p.z) + 1.0f : ceil(p.z) - 1.0f) - offset - ua.z) / du.z);
  return fmax(tn, t);
}

/* Path weight of a piece of length l with constant sigma_t and
 * transmittance T = exp(-sigma_t l): w = int_0^l exp(-sigma_t s) ds, with its
 * series for small optical depth. */
inline float3 rs_piece_path(float3 st, float l, float3 T)
{
  const float3 tau = st * l;
  float3 w;
  w.x = tau.x > 1e-3f ? (1.0f - T.x) / st.x : l * (1.0f - 0.5f * tau.x);
  w.y = tau.y > 1e-3f ? (1.0f - T.y) / st.y : l * (1.0f - 0.5f * tau.y);
  w.z = tau.z > 1e-3f ? (1.0f - T.z) / st.z : l * (1.0f - 0.5f * tau.z);
  return w;
}

#ifdef cl_khr_int64_base_atomics
#pragma OPENCL EXTENSION cl_khr_int64_base_atomics : enable
inline void rs_add_fixed(__global ulong* acc, float value, float scale)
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
inline void rs_add_fixed(__global ulong* acc, float value, float scale)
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
 * (a + 1/2) texel along U, V from the map's corner), in fixed point. plane_o.w
 * > 0 enables it; plane_map = (corner along U, corner along V, texel, 0), all
 * in h units. */
inline void rs_plane_deposit(float3 x, float3 d, float3 P, __global ulong* plane_acc,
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
    __global ulong* acc = plane_acc + 3 * ((size_t)ia + (size_t)plane_dims.x * ib);
    rs_add_fixed(acc, w * P.x, scale);
    rs_add_fixed(acc + 1, w * P.y, scale);
    rs_add_fixed(acc + 2, w * P.z, scale);
  }
}

/* The pending history entry of a ray: one voxel visit being accumulated. */
typedef struct
{
  int voxel;
  float3 phi; /* power-weighted path, w P */
  float3 sc;  /* scattered power, sigma_s w P */
} rs_entry;

inline void rs_flush(rs_entry* e, __global float4* hist, int* nent)
{
  if (e->voxel >= 0)
  {
    hist[2 * (*nent)] = (float4)(e->phi, as_float(e->voxel));
    hist[2 * (*nent) + 1] = (float4)(e->sc, 0.0f);
    ++(*nent);
  }
  e->voxel = -1;
  e->phi = (float3)(0.0f);
  e->sc = (float3)(0.0f);
}

__kernel void rs_march(__global float4* ray_x, __global float4* ray_v, __global float4* ray_P,
  __global uint4* ray_meta, __global float4* tally_absorbed, __global float4* tally_scattered,
  __global float4* tally_escaped, __global float4* tally_entered, __global float4* tally_roulette,
  __global float4* history, __global int* hist_count, __global const float4* sigma_s,
  __global const float4* sigma_a, __global const float4* grad_n, __global const uchar* flag,
  __global const uchar* cell_occ, __global const uchar* brick_occ, __global int* alive_count,
  __global float4* path_out, int path_max, int max_steps, int num_rays, int4 dims, int pad,
  float4 spacing, __global ulong* plane_acc, float4 plane_o, float4 plane_n, float4 plane_u,
  float4 plane_v, float4 plane_map, int2 plane_dims, float plane_scale)
{
  const int r = get_global_id(0);
  if (r >= num_rays)
  {
    return;
  }
  const int4 pd = (int4)(dims.x + 2 * pad, dims.y + 2 * pad, dims.z + 2 * pad, 0);
  const int4 cd = (int4)(pd.x - 1, pd.y - 1, pd.z - 1, 0);
  const int4 bd = (int4)((cd.x + RS_BRICK - 1) / RS_BRICK, (cd.y + RS_BRICK - 1) / RS_BRICK,
    (cd.z + RS_BRICK - 1) / RS_BRICK, 0);
  const float3 s = spacing.xyz;
  const float3 inv_s = (float3)(1.0f) / s;
  /* Padded box and material box, in x units. */
  const float3 pad_lo = (float3)(0.0f);
  const float3 pad_hi = convert_float3(cd.xyz) * s;
  const float3 mat_lo = (float3)((float)pad) * s;
  const float3 mat_hi = (convert_float3(dims.xyz) + (float)(pad - 1)) * s;
  const float3 idx_hi = convert_float3(dims.xyz) - 1.0f;

  uint4 meta = ray_meta[r]; /* x: rng state, y: status, z: steps, w: flags */
  uint rng = meta.x;
  __global float4* hist = history + (size_t)r * RS_HCAP * 2;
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
    /* |v| = n at the start (the light may sit inside a refractive medium). */
    v = normalize(v) * rs_trilinear(grad_n, x * inv_s, pd).w;
    meta.w &= ~RS_FLAG_INIT_V;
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
      rs_plane_deposit(x, normalize(v), P, plane_acc, plane_o, plane_n, plane_u, plane_v,
        plane_map, plane_dims, plane_scale);
      P = (float3)(0.0f);
      meta.y = RS_ESCAPED;
      break;
    }
    const int3 c = clamp(convert_int3(floor(up)), (int3)(0), cd.xyz - 1);
    const int3 b = c / RS_BRICK;
    const float3 dir = normalize(v);
    float3 x1;
    int bend = 0;
    if (!brick_occ[rs_lin3(b, bd)])
    {
      /* Empty brick: straight line, nothing to interact with. */
      const float3 lo = convert_float3(b * RS_BRICK) * s;
      const float3 hi = convert_float3(min((b + 1) * RS_BRICK, cd.xyz)) * s;
      x1 = x + (rs_exit_t(x, dir, lo, hi) + RS_SKIP_EPS) * dir;
    }
    else if (!cell_occ[rs_lin3(c, cd)])
    {
      /* Empty cell inside an occupied brick. */
      const float3 lo = convert_float3(c) * s;
      const float3 hi = convert_float3(c + 1) * s;
      x1 = x + (rs_exit_t(x, dir, lo, hi) + RS_SKIP_EPS) * dir;
    }
    else
    {
      /* One step of the ray equation (Eq. 2-3, second order); |x1 - x| <=
       * delta bounds the pieces per step (RS_MAX_PIECES). */
      x1 = rs_ray_step(x, &v, grad_n, inv_s, pd);
      bend = 1;
      meta.z += 1u;
    }

    /* Deposit along the straight segment x -> x1 inside the material box. */
    float t0, t1;
    if (rs_clip(x, x1, mat_lo, mat_hi, &t0, &t1))
    {
      if (!(meta.w & RS_FLAG_ENTERED))
      {
        meta.w |= RS_FLAG_ENTERED;
        entered += P;
      }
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
        const float tn = piece == RS_MAX_PIECES - 1 ? t1 : rs_piece_end(ua, du, t, t1, 0.5f);
        const float l = (tn - t) * L;
        if (l > 0.0f)
        {
          const float3 um = ua + du * (0.5f * (t + tn));
          const float3 ss = rs_trilinear(sigma_s, um, dims).xyz;
          const float3 sa = rs_trilinear(sigma_a, um, dims).xyz;
          const float3 st = ss + sa;
          const float3 T = exp(-st * l);
          const float3 wP = rs_piece_path(st, l, T) * P;
          absorbed += sa * wP;
          scattered += ss * wP;
          const int vox = rs_lin3(j, dims);
          if (flag[rs_lin3(j + pad, pd)])
          {
            if (vox != e.voxel)
            {
              rs_flush(&e, hist, &nent);
              e.voxel = vox;
            }
            e.phi += wP;
            e.sc += ss * wP;
          }
          P *= T;
        }
        t = tn;
      }
    }

    if (bend)
    {
      if (path_max > 0 && meta.z <= (uint)path_max)
      {
        path_out[(size_t)r * path_max + meta.z - 1u] = (float4)(x1, 1.0f);
      }
      /* Russian roulette on weak rays. */
      const float pm = fmax(P.x, fmax(P.y, P.z));
      if (pm < RS_ROULETTE * P0)
      {
        const float q = pm / (RS_ROULETTE * P0);
        if (q > 0.0f && rs_uniform(&rng) < q)
        {
          roulette += P * (1.0f / q - 1.0f);
          P *= 1.0f / q;
        }
        else
        {
          roulette -= P;
          P = (float3)(0.0f);
          meta.y = RS_KILLED;
        }
      }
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
__kernel void rs_transfer(__global const float4* history, __global const int* hist_count,
  __global ulong* acc_phi, __global ulong* acc_sc, int num_rays, float scale, int with_scatter)
{
  const int gid = get_global_id(0);
  const int r = gid / RS_HCAP;
  const int slot = gid - r * RS_HCAP;
  if (r >= num_rays || slot >= hist_count[r])
  {
    return;
  }
  const float4 a = history[2 * (size_t)gid];
  const float4 b = history[2 * (size_t)gid + 1];
  const int vox = as_int(a.w);
  rs_add_fixed(acc_phi + 3 * (size_t)vox, a.x, scale);
  rs_add_fixed(acc_phi + 3 * (size_t)vox + 1, a.y, scale);
  rs_add_fixed(acc_phi + 3 * (size_t)vox + 2, a.z, scale);
  if (with_scatter)
  {
    rs_add_fixed(acc_sc + 3 * (size_t)vox, b.x, scale);
    rs_add_fixed(acc_sc + 3 * (size_t)vox + 1, b.y, scale);
    rs_add_fixed(acc_sc + 3 * (size_t)vox + 2, b.z, scale);
  }
}

/*
 * View pass (paper Sec. III-D): one work item per pixel marches camera rays
 * with the same ray equation as the light rays, so they bend in
 * gradient-index media. Along a ray the basic radiance L / n^2 is conserved
 * except for extinction and in-scattering,
 *   d(L / n^2) / ds = -sigma_t L / n^2 + sigma_s phi / (4 pi n^2),
 * phi the irradiance volume and the phase function isotropic. Per straight
 * piece of length l (a step clipped to the material box and split at the grid
 * planes, where the trilinear fields have kinks), with sigma_t and the source
 * S = sigma_s phi / (4 pi n^2) sampled at its midpoint:
 *   L += T S (1 - exp(-sigma_t l)) / sigma_t,   T *= exp(-sigma_t l).
 * Leaving the padded box the ray goes straight to the ground plane (Lambertian,
 * radiance albedo / pi times its irradiance) or to the environment.
 *
 * The plane's irradiance is what the light rays deposited on it after leaving
 * the medium (plane_E, bilinear) plus, from each light whose straight path to
 * the point misses the launch box (the padded box), the unobstructed E cos
 * theta: light crossing the box is exactly the launched rays, so transmitted,
 * refracted and focused light (caustics) is counted once. Inside the deposit
 * map the unobstructed part is added to the map's texels, blurred like the
 * deposits (rs_plane_direct_map), so the sum has no seam at the box's shadow.
 *
 * Units: positions in h (as rs_march); sigma_t and S per h; radiance in W /
 * (world unit^2 sr). view[] holds the camera, plane, environment frame and
 * lights (index constants below).
 */
#define RS_V_CAM_POS 0   /* xyz, w: 1 = parallel projection */
#define RS_V_CAM_FWD 1   /* xyz, w: tan(view angle / 2) */
#define RS_V_CAM_RIGHT 2 /* xyz, w: parallel scale (h) */
#define RS_V_CAM_UP 3    /* xyz, w: aspect = width / height */
#define RS_V_PLANE_O 4   /* xyz, w: 1 = plane enabled */
#define RS_V_PLANE_N 5   /* xyz, w: 1 = checkerboard */
#define RS_V_PLANE_U 6   /* xyz, w: checker size (h) */
#define RS_V_PLANE_V 7   /* xyz, w: dark-square factor */
#define RS_V_ALBEDO 8    /* xyz */
#define RS_V_PLANE_MAP 9 /* corner along U, corner along V, texel (h), h (world units) */
#define RS_V_ENV_UP 10   /* xyz, w: 1 = environment map */
#define RS_V_ENV_RIGHT 11
#define RS_V_ENV_FWD 12
#define RS_V_LIGHTS 13 /* 4 per light: (type, cos cone, 0, 0), position, direction, strength */

#define RS_PI 3.14159265358979f

/* Entry and exit parameters of the line o + t d through the box [lo, hi]. */
inline int rs_slab(float3 o, float3 d, float3 lo, float3 hi, float* t0, float* t1)
{
  float a = -FLT_MAX, b = FLT_MAX;
  for (int c = 0; c < 3; ++c)
  {
    const float oc = c == 0 ? o.x : (c == 1 ? o.y : o.z);
    const float dc = c == 0 ? d.x : (c == 1 ? d.y : d.z);
    const float lc = c == 0 ? lo.x : (c == 1 ? lo.y : lo.z);
    const float hc = c == 0 ? hi.x : (c == 1 ? hi.y : hi.z);
    if (dc == 0.0f)
    {
      if (oc < lc || oc > hc)
      {
        return 0;
      }
      continue;
    }
    float ta = (lc - oc) / dc, tb = (hc - oc) / dc;
    if (ta > tb)
    {
      const float tmp = ta;
      ta = tb;
      tb = tmp;
    }
    a = fmax(a, ta);
    b = fmin(b, tb);
  }
  *t0 = a;
  *t1 = b;
  return a < b;
}

/* Distance along (o, d) to the plane's front side, or -1 (none, or its back). */
inline float rs_plane_hit(float3 o, float3 d, __global const float4* view, int* front)
{
  const float4 po = view[RS_V_PLANE_O];
  const float3 n = view[RS_V_PLANE_N].xyz;
  *front = 0;
  if (po.w <= 0.0f)
  {
    return -1.0f;
  }
  const float dn = dot(d, n);
  if (dn == 0.0f)
  {
    return -1.0f;
  }
  const float t = dot(po.xyz - o, n) / dn;
  if (!(t > 0.0f))
  {
    return -1.0f;
  }
  *front = dn < 0.0f;
  return t;
}

/* Unobstructed irradiance of the ground plane at p (W / world unit^2): the
 * lights whose straight path to p misses the launch box. */
inline float3 rs_plane_direct(float3 p, __global const float4* view, int lights, float3 box_hi)
{
  const float3 n = view[RS_V_PLANE_N].xyz;
  const float h = view[RS_V_PLANE_MAP].w;
  float3 E = (float3)(0.0f);
  for (int i = 0; i < lights; ++i)
  {
    __global const float4* L = view + RS_V_LIGHTS + 4 * i;
    const float3 strength = L[3].xyz;
    float t0, t1;
    if (L[0].x == 0.0f)
    {
      /* directional: irradiance across the beam, travelling along L[2] */
      const float3 l = L[2].xyz;
      const float c = -dot(l, n);
      if (c > 0.0f && !(rs_slab(p, -l, (float3)(0.0f), box_hi, &t0, &t1) && t1 > 0.0f))
      {
        E += strength * c;
      }
    }
    else
    {
      /* point or spot: radiant intensity, 1 / r^2 in world units */
      const float3 w = L[1].xyz - p;
      const float r = length(w);
      const float3 wl = w / r;
      const float c = dot(wl, n);
      if (c <= 0.0f || (L[0].x == 2.0f && dot(-wl, L[2].xyz) < L[0].y))
      {
        continue;
      }
      if (rs_slab(p, wl, (float3)(0.0f), box_hi, &t0, &t1) && t1 > 0.0f && t0 < r)
      {
        continue;
      }
      E += strength * c / (r * r * h * h);
    }
  }
  return E;
}

/* Irradiance of the ground plane at p (W / world unit^2). Inside the deposit
 * map (between its texel centres) it is the map's, which holds the light
 * rays' deposits plus the unobstructed light blurred by the same bilinear
 * kernel (rs_plane_direct_map), so that the two add up without a seam where
 * the launch box's shadow ends; outside the map it is the unobstructed light. */
inline float3 rs_plane_irradiance(float3 p, __global const float4* view,
  __global const float4* plane_E, int4 counts, float3 box_hi)
{
  const float3 rel = p - view[RS_V_PLANE_O].xyz;
  const float4 map = view[RS_V_PLANE_MAP];
  const float a = (dot(rel, view[RS_V_PLANE_U].xyz) - map.x) / map.z - 0.5f;
  const float b = (dot(rel, view[RS_V_PLANE_V].xyz) - map.y) / map.z - 0.5f;
  if (counts.x > 1 && counts.y > 1 && a >= 0.0f && b >= 0.0f && a <= (float)(counts.x - 1) &&
    b <= (float)(counts.y - 1))
  {
    const int a0 = min((int)a, counts.x - 2), b0 = min((int)b, counts.y - 2);
    const float ta = a - (float)a0, tb = b - (float)b0;
    const int i = a0 + counts.x * b0;
    return mix(mix(plane_E[i].xyz, plane_E[i + 1].xyz, ta),
      mix(plane_E[i + counts.x].xyz, plane_E[i + counts.x + 1].xyz, ta), tb);
  }
  return rs_plane_direct(p, view, counts.z, box_hi);
}

/* Adds to each texel of the deposit map the unobstructed irradiance blurred
 * by the deposits' bilinear splat (a tent of one texel each way, by the
 * midpoint rule on 4 x 4 cells of half a texel). */
__kernel void rs_plane_direct_map(__global float4* plane_E, __global const float4* view,
  int4 counts, int4 dims, int pad, float4 spacing)
{
  const int a = get_global_id(0), b = get_global_id(1);
  if (a >= counts.x || b >= counts.y)
  {
    return;
  }
  const int4 cd = (int4)(dims.x + 2 * pad - 1, dims.y + 2 * pad - 1, dims.z + 2 * pad - 1, 0);
  const float3 box_hi = convert_float3(cd.xyz) * spacing.xyz;
  const float4 map = view[RS_V_PLANE_MAP];
  const float3 U = view[RS_V_PLANE_U].xyz, V = view[RS_V_PLANE_V].xyz;
  const float3 centre = view[RS_V_PLANE_O].xyz + (map.x + ((float)a + 0.5f) * map.z) * U +
    (map.y + ((float)b + 0.5f) * map.z) * V;
  const float s[4] = { -0.75f, -0.25f, 0.25f, 0.75f };
  const float w[4] = { 0.125f, 0.375f, 0.375f, 0.125f };
  float3 E = (float3)(0.0f);
  for (int j = 0; j < 4; ++j)
  {
    for (int i = 0; i < 4; ++i)
    {
      const float3 p = centre + map.z * (s[i] * U + s[j] * V);
      E += (w[i] * w[j]) * rs_plane_direct(p, view, counts.z, box_hi);
    }
  }
  plane_E[a + counts.x * b] += (float4)(E, 0.0f);
}

/* Radiance of the environment towards d (bilinear, wrapping in u). */
inline float3 rs_environment(float3 d, __global const float4* view, __global const float4* env,
  int2 env_dims)
{
  if (view[RS_V_ENV_UP].w <= 0.0f)
  {
    return (float3)(0.0f);
  }
  const float W = (float)env_dims.x, H = (float)env_dims.y;
  const float u =
    0.5f + atan2(dot(d, view[RS_V_ENV_RIGHT].xyz), dot(d, view[RS_V_ENV_FWD].xyz)) / (2.0f * RS_PI);
  const float v = 0.5f + asin(clamp(dot(d, view[RS_V_ENV_UP].xyz), -1.0f, 1.0f)) / RS_PI;
  const float x = u * W - 0.5f;
  const float y = clamp(v * H - 0.5f, 0.0f, H - 1.0f);
  const int x0 = (int)floor(x);
  const int y0 = min((int)floor(y), max(env_dims.y - 2, 0));
  const float tx = x - (float)x0;
  const float ty = env_dims.y > 1 ? y - (float)y0 : 0.0f;
  const int xa = ((x0 % env_dims.x) + env_dims.x) % env_dims.x;
  const int xb = (xa + 1) % env_dims.x;
  const int ya = y0, yb = min(y0 + 1, env_dims.y - 1);
  const float3 c00 = env[xa + env_dims.x * ya].xyz, c10 = env[xb + env_dims.x * ya].xyz;
  const float3 c01 = env[xa + env_dims.x * yb].xyz, c11 = env[xb + env_dims.x * yb].xyz;
  return mix(mix(c00, c10, tx), mix(c01, c11, tx), ty);
}

/* Hash of a pixel and sample for the sample offsets. */
inline uint rs_hash(uint x)
{
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

__kernel void rs_view(__global const float4* grad_n, __global const float4* sigma_t,
  __global const float4* source, __global const uchar* cell_occ, __global const uchar* brick_occ,
  __global const float4* plane_E, __global const float4* env, __global const float4* view,
  __global float4* radiance, __global float4* transmit, __global float4* exit_dir,
  __global uint* steps_out, int4 dims, int pad, float4 spacing, int4 image, int4 counts,
  int2 env_dims, int row0, int rows, int want_exit)
{
  const int i = get_global_id(0);
  const int j = row0 + (int)get_global_id(1);
  if (i >= image.x || j >= row0 + rows || j >= image.y)
  {
    return;
  }
  const int4 pd = (int4)(dims.x + 2 * pad, dims.y + 2 * pad, dims.z + 2 * pad, 0);
  const int4 cd = (int4)(pd.x - 1, pd.y - 1, pd.z - 1, 0);
  const int4 bd = (int4)((cd.x + RS_BRICK - 1) / RS_BRICK, (cd.y + RS_BRICK - 1) / RS_BRICK,
    (cd.z + RS_BRICK - 1) / RS_BRICK, 0);
  const float3 s = spacing.xyz;
  const float3 inv_s = (float3)(1.0f) / s;
  const float3 pad_hi = convert_float3(cd.xyz) * s;
  const float3 mat_lo = (float3)((float)pad) * s;
  const float3 mat_hi = (convert_float3(dims.xyz) + (float)(pad - 1)) * s;
  const int max_steps = counts.w;

  const float4 cp = view[RS_V_CAM_POS], cf = view[RS_V_CAM_FWD];
  const float4 cr = view[RS_V_CAM_RIGHT], cu = view[RS_V_CAM_UP];
  const int spp = image.z;
  const uint pixel = (uint)i + (uint)image.x * (uint)j;
  const uint h0 = rs_hash(pixel ^ rs_hash((uint)image.w));
  const float r1 = (float)(h0 >> 8) * (1.0f / 16777216.0f);
  const float r2 = (float)(rs_hash(h0) >> 8) * (1.0f / 16777216.0f);

  float3 L_sum = (float3)(0.0f), T_sum = (float3)(0.0f), d_sum = (float3)(0.0f);
  uint nsteps = 0;
  for (int k = 0; k < spp; ++k)
  {
    /* Sample offset in the pixel: its centre, or an R2 sequence rotated per pixel. */
    float ox = 0.5f, oy = 0.5f;
    if (spp > 1)
    {
      ox = r1 + 0.7548776662f * (float)k;
      oy = r2 + 0.5698402910f * (float)k;
      ox -= floor(ox);
      oy -= floor(oy);
    }
    const float sx = (2.0f * ((float)i + ox) / (float)image.x - 1.0f) * cu.w;
    const float sy = 2.0f * ((float)j + oy) / (float)image.y - 1.0f;
    float3 o, d;
    if (cp.w > 0.0f)
    {
      o = cp.xyz + cr.w * (sx * cr.xyz + sy * cu.xyz);
      d = cf.xyz;
    }
    else
    {
      o = cp.xyz;
      d = normalize(cf.xyz + cf.w * (sx * cr.xyz + sy * cu.xyz));
    }

    float3 Lb = (float3)(0.0f); /* basic radiance L / n^2 gathered so far */
    float3 T = (float3)(1.0f);
    float n_cam2 = 1.0f;
    int front = 0;
    float tp = rs_plane_hit(o, d, view, &front);
    float tb0, tb1;
    if (rs_slab(o, d, (float3)(0.0f), pad_hi, &tb0, &tb1) && tb1 > 0.0f &&
      (tp < 0.0f || tp > fmax(tb0, 0.0f)))
    {
      float3 x = o + fmax(tb0, 0.0f) * d;
      const float n0 = rs_trilinear(grad_n, x * inv_s, pd).w;
      if (tb0 <= 0.0f)
      {
        n_cam2 = n0 * n0; /* the camera sits inside the medium */
      }
      float3 v = d * n0;
      int iter = 0;
      while (iter < max_steps)
      {
        const float3 up = x * inv_s;
        if (up.x < -1e-3f || up.y < -1e-3f || up.z < -1e-3f || up.x > (float)cd.x + 1e-3f ||
          up.y > (float)cd.y + 1e-3f || up.z > (float)cd.z + 1e-3f)
        {
          break;
        }
        ++iter;
        const int3 c = clamp(convert_int3(floor(up)), (int3)(0), cd.xyz - 1);
        const int3 b = c / RS_BRICK;
        const float3 dir = normalize(v);
        float3 x1;
        if (!brick_occ[rs_lin3(b, bd)])
        {
          const float3 lo = convert_float3(b * RS_BRICK) * s;
          const float3 hi = convert_float3(min((b + 1) * RS_BRICK, cd.xyz)) * s;
          x1 = x + (rs_exit_t(x, dir, lo, hi) + RS_SKIP_EPS) * dir;
        }
        else if (!cell_occ[rs_lin3(c, cd)])
        {
          const float3 lo = convert_float3(c) * s;
          const float3 hi = convert_float3(c + 1) * s;
          x1 = x + (rs_exit_t(x, dir, lo, hi) + RS_SKIP_EPS) * dir;
        }
        else
        {
          x1 = rs_ray_step(x, &v, grad_n, inv_s, pd); /* as for the light rays */
          ++nsteps;
        }
        float t0, t1;
        if (rs_clip(x, x1, mat_lo, mat_hi, &t0, &t1))
        {
          /* Pieces between the grid planes, where the trilinear fields are
           * smooth, so that the midpoint samples do not straddle a kink. */
          const float L = length(x1 - x);
          const float3 ua = x * inv_s - (float)pad;
          const float3 du = x1 * inv_s - (float)pad - ua;
          float t = t0;
          for (int piece = 0; piece < RS_MAX_PIECES && t < t1; ++piece)
          {
            const float tn = piece == RS_MAX_PIECES - 1 ? t1 : rs_piece_end(ua, du, t, t1, 0.0f);
            const float l = (tn - t) * L;
            if (l > 0.0f)
            {
              const float3 um = ua + du * (0.5f * (t + tn));
              const float3 st = rs_trilinear(sigma_t, um, dims).xyz;
              const float3 S = rs_trilinear(source, um, dims).xyz;
              const float3 Tp = exp(-st * l);
              Lb += T * S * rs_piece_path(st, l, Tp);
              T *= Tp;
            }
            t = tn;
          }
        }
        x = x1;
        if (fmax(T.x, fmax(T.y, T.z)) < 1e-7f)
        {
          T = (float3)(0.0f); /* opaque: nothing behind shows */
          break;
        }
      }
      o = x;
      d = normalize(v);
      tp = rs_plane_hit(o, d, view, &front);
    }
    if (fmax(T.x, fmax(T.y, T.z)) > 0.0f)
    {
      if (tp > 0.0f)
      {
        if (front)
        {
          const float3 p = o + tp * d;
          float3 albedo = view[RS_V_ALBEDO].xyz;
          if (view[RS_V_PLANE_N].w > 0.0f)
          {
            const float3 rel = p - view[RS_V_PLANE_O].xyz;
            const float size = view[RS_V_PLANE_U].w;
            const int ia = (int)floor(dot(rel, view[RS_V_PLANE_U].xyz) / size);
            const int ib = (int)floor(dot(rel, view[RS_V_PLANE_V].xyz) / size);
            if ((ia + ib) & 1)
            {
              albedo *= view[RS_V_PLANE_V].w;
            }
          }
          Lb += T * (albedo / RS_PI) * rs_plane_irradiance(p, view, plane_E, counts, pad_hi);
        }
        /* the plane's back is black */
      }
      else
      {
        Lb += T * rs_environment(d, view, env, env_dims);
      }
    }
    L_sum += n_cam2 * Lb;
    T_sum += T;
    d_sum += d;
  }
  const float inv = 1.0f / (float)spp;
  const size_t out = (size_t)pixel;
  radiance[out] = (float4)(L_sum * inv, 0.0f);
  transmit[out] = (float4)(T_sum * inv, 0.0f);
  if (want_exit)
  {
    exit_dir[out] = (float4)(d_sum * inv, 0.0f);
  }
  steps_out[out] = nsteps;
}
