/*
 * Multiple scattering: lattice-Boltzmann lighting (LBL, Geist et al. 2004),
 * blocked as in Bernabei et al. 2012, Sec. III-C, Fig. 5.
 * The collision operator and its mapping from sigma_s, sigma_a and h are
 * derived in Documentation/lattice-boltzmann.md.
 *
 * Lattice: one site per material point, 6 directions c_i (0: +x, 1: -x,
 * 2: +y, 3: -y, 4: +z, 5: -z; the opposite of i is i ^ 1), RGB densities in
 * the xyz of a float4 (power, normalised). The state between steps is the
 * post-collision density f*_i(r). One step is
 *   stream:  f_i(r) = T(r - c_i -> r) f*_i(r - c_i) + (1 - T(r -> r - c_i)) f*_(i^1)(r)
 *   collide: f*_i(r) = a [(1 - s) f_i(r) + s/6 sum_j f_j(r)]
 * with, per channel, the survival a = exp(-sigma_a h) per hop and the lattice
 * scattering fraction s = 2 tau_t / (2 + tau_t), tau_t = sigma_t h, which
 * makes the lattice's diffusion coefficient h (2 - s) / (6 s) equal to
 * D = 1 / (3 sigma_t). At albedo 1 (a = 1) the collision conserves sum_i f_i
 * exactly. T is the transmitted fraction of a hop (rs_transmit; the rest is
 * reflected back): it makes the equilibrium density proportional to n^2 and
 * the reflection of diffuse flux at an index step that of Snell's law, and
 * leaves diffusion across a smooth gradient unhindered. The lattice holds the medium's
 * sites (sigma_t > 0 in some channel); outside it, in the grid's empty
 * voxels and beyond the grid, is vacuum (n = 1): the transmitted part of a
 * hop out of the medium escapes (or, in the test-only reflecting mode,
 * everything is reflected).
 *
 * Fluence: the density present at a site during a step travels one hop h,
 * decaying by a, so it adds the path w sum_i f_i with w = (1 - a) / sigma_a
 * (-> h as sigma_a -> 0) and is absorbed by (1 - a) sum_i f_i = sigma_a w
 * sum_i f_i: the absorbed power is sum(sigma_a phi V), which the host forms
 * from the compensated fluence sums (LatticePass::Finish), so the budget
 * injected = absorbed + escaped + remaining holds to float rounding of the
 * final sums, however many steps ran (escaped is a compensated sum too).
 *
 * Per-site parameters (rs_lbl_params): P0 = (s_r, s_g, s_b, n; 0 for vacuum),
 * P1 = (a_r, a_g, a_b, T) with T the transmission of a hop into vacuum
 * (rs_vacuum_transmit), P2 = (w_r, w_g, w_b, interior) with w in h units and
 * interior 1 where all 6 neighbours are medium sites of the same n.
 *
 * Every kernel takes the lattice's dimensions and scalars in one
 * rs_lattice_params (rsDeviceTypes.h). Compile-time constants (-D): RS_B
 * (block edge b), RS_STEPS (LBL steps per launch of the blocked kernel),
 * RS_CONTIGUOUS_SHARES (1 on CPU devices: rs_share), RS_REFLECT (test only:
 * 1, every wall reflects; 2, the grid's walls across x and y reflect, a
 * laterally infinite slab).
 */

#ifndef RS_B
#define RS_B 4
#endif
#ifndef RS_STEPS
#define RS_STEPS 8
#endif
#ifndef RS_REFLECT
#define RS_REFLECT 0
#endif

#define RS_B3 (RS_B * RS_B * RS_B)

static inline int4 rs_dir(int i)
{
  const int s = (i & 1) ? -1 : 1;
  return (int4)(i / 2 == 0 ? s : 0, i / 2 == 1 ? s : 0, i / 2 == 2 ? s : 0, 0);
}

/* Index of a block's face site (two coordinates other than direction i's axis). */
static inline int rs_face_site(int i, int4 l)
{
  const int ax = i / 2;
  const int u = ax == 0 ? l.y : l.x;
  const int v = ax == 2 ? l.y : l.z;
  return u + RS_B * v;
}

static inline int rs_inside(int4 p, int4 d)
{
  return p.x >= 0 && p.y >= 0 && p.z >= 0 && p.x < d.x && p.y < d.y && p.z < d.z;
}

/* Whether a hop in direction i from vacuum at src is a reflection off a
 * test-only wall (RS_REFLECT) rather than an escape. */
static inline int rs_wall(int i, int4 src, int4 d)
{
  return RS_REFLECT == 1 || (RS_REFLECT == 2 && i / 2 < 2 && !rs_inside(src, d));
}

/* Transmitted fraction of a hop from index n0 to n1 (n1 = 1 for a hop out
 * of the medium into vacuum); the rest, 1 - T, is reflected back into the
 * opposite direction at the same site (a negative share for T > 1: the hop
 * up an index step draws it from the opposite direction). With
 * q2 = (n_low / n_high)^2 and m = (1 - q2)^(3/2),
 *   T_down = 2 q2 / (1 + q2 + 2m/3),   T_up = 2 / (1 + q2 + 2m/3).
 * Diffuse light at a step without Fresnel reflection (P1 radiance
 * (phi + 3 mu J) / 4 pi on each side) loses by total internal reflection the
 * share 1 - q2 of the isotropic part of the partial current going down and
 * only m of its flux part (the rays beyond the critical angle carry little
 * normal flux); going up everything is transmitted: phi_low = q2 phi_high -
 * 2 m J. The lattice's two-stream balance across a hop (partial currents
 * F/6 +- J/2, F = sum_i f_i <-> phi) reproduces both conditions with these T:
 * T_down / T_up = q2 is detailed balance for an equilibrium density
 * proportional to n^2, and 3 (2 - T_down - T_up) / T_up = 2 m is the flux
 * part's reflection (Documentation/lattice-boltzmann.md). T_up rises to 1.2
 * as q2 -> 0 (1.162 at n = 1.5): its negative reflected share is owed and paid from later
 * arrivals (rs_lbl_global_step), so densities stay non-negative. Across a smooth gradient
 * m = O(dn^(3/2)) per hop, so the lattice's diffusion coefficient stays
 * 1 / (3 sigma_t), as in the diffusion equation of a graded index,
 * J = -D (grad phi - phi grad ln n^2). */
static inline float rs_transmit(float n0, float n1)
{
  const float lo = fmin(n0, n1), hi = fmax(n0, n1);
  const float q2 = (lo / hi) * (lo / hi);
  const float c2 = 1.0f - q2;
  const float up = 2.0f / (1.0f + q2 + (2.0f / 3.0f) * c2 * sqrt(c2));
  return n1 < n0 ? q2 * up : up;
}

/* Whether point q is a medium site (sigma_t > 0, in front of the plane); the
 * test-only reflecting walls (RS_REFLECT) mirror the medium across them. */
static inline int rs_occupied(__global const float4* fields, int4 q, rs_lattice_params lat)
{
  const int4 d = lat.dims;
  if (RS_REFLECT == 1)
  {
    q = clamp(q, (int4)(0), d - (int4)(1));
  }
  else if (RS_REFLECT == 2)
  {
    q.xy = clamp(q.xy, (int2)(0), d.xy - (int2)(1));
  }
  if (!rs_inside(q, d))
  {
    return 0;
  }
  const int qid = rs_lin(q.x, q.y, q.z, d);
  const float3 tq = rs_field(fields, RS_FIELD_SIGMA_S, d)[qid].xyz +
    rs_field(fields, RS_FIELD_SIGMA_A, d)[qid].xyz;
  const float height = dot(lat.plane.xyz, convert_float3(q.xyz)) + lat.plane.w;
  const int behind = any(lat.plane != (float4)(0.0f)) && !(height > 0.0f);
  return (tq.x > 0.0f || tq.y > 0.0f || tq.z > 0.0f) && !behind;
}

/* The staircase factor g = |nu_x| + |nu_y| + |nu_z| of the medium's surface
 * at site r: the axis faces of the lattice expose g times the area of a
 * surface with unit normal nu. nu is the occupancy gradient over the 26
 * neighbours (weights 1/d^2); where it vanishes (a sheet or a lone site, whose
 * faces are flat) g = 1. */
static inline float rs_staircase(__global const float4* fields, int4 r, rs_lattice_params lat)
{
  float3 grad = (float3)(0.0f);
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int d2 = dx * dx + dy * dy + dz * dz;
        if (d2 > 0)
        {
          const float occ = (float)rs_occupied(fields, r + (int4)(dx, dy, dz, 0), lat);
          grad += occ * (float3)(dx, dy, dz) / (float)d2;
        }
      }
  const float len = length(grad);
  const float g = len > 1e-3f ? (fabs(grad.x) + fabs(grad.y) + fabs(grad.z)) / len : 1.0f;
  return clamp(g, 1.0f, 1.7320508f);
}

/* Transport theory's extrapolation length sigma_t lambda of a conservative
 * half-space of index n with total internal reflection at the surface (rays
 * with mu < mu_c = sqrt(1 - 1/n^2) reflect specularly, the others leave; no
 * Fresnel reflection, as in the reference renderer), from a discrete-
 * ordinates solution of the Milne problem
 * (Reference/Testing/Validation/milne_tir.py; 0.71037 at n = 1, Milne's
 * 0.71045). Marshak's condition with total internal reflection plus Milne's
 * correction over Marshak's 2/3, 2 (1 + m) / (3 q2) + 0.0437, overestimates
 * it by 9% at n = 1.2 to 1.35 and 8% at n = 1.5. Linear in n between the
 * nodes (1 to 1.5 by 0.05, to 2 by 0.1, to 3 by 0.2); beyond 3, Marshak's
 * value scaled by the ratio at 3. */
__constant float rs_milne_tir_n[21] = { 1.00f, 1.05f, 1.10f, 1.15f, 1.20f, 1.25f, 1.30f, 1.35f,
  1.40f, 1.45f, 1.50f, 1.60f, 1.70f, 1.80f, 1.90f, 2.00f, 2.20f, 2.40f, 2.60f, 2.80f, 3.00f };
__constant float rs_milne_tir_lambda[21] = { 0.71037f, 0.76692f, 0.85067f, 0.95270f, 1.06958f,
  1.19929f, 1.34049f, 1.49223f, 1.65380f, 1.82465f, 2.00436f, 2.38909f, 2.80598f, 3.25367f,
  3.73123f, 4.23795f, 5.33700f, 6.54806f, 7.86944f, 9.30010f, 10.83934f };

static inline float rs_milne_length(float n)
{
  if (!(n > 1.0f))
  {
    return rs_milne_tir_lambda[0];
  }
  if (n >= 3.0f)
  {
    const float q2 = 1.0f / (n * n), c2 = 1.0f - q2;
    const float marshak = 2.0f * (1.0f + c2 * sqrt(c2)) / (3.0f * q2) + (0.7104f - 2.0f / 3.0f);
    return marshak * (10.83934f / 11.07205f);
  }
  int i = 0;
  while (i < 19 && n >= rs_milne_tir_n[i + 1])
  {
    ++i;
  }
  const float u = (n - rs_milne_tir_n[i]) / (rs_milne_tir_n[i + 1] - rs_milne_tir_n[i]);
  return mix(rs_milne_tir_lambda[i], rs_milne_tir_lambda[i + 1], u);
}

/* Transmitted fraction T of a hop out of a medium of index n into vacuum,
 * where the surface's staircase factor is g; the rest, 1 - T, is reflected
 * back (a negative share for T > 1, owed: rs_pay_vacuum_debt).
 * In the normalisation of the fluence tally (phi <-> sum_i f_i, under which
 * D = 1 / (3 sigma_t)) the lattice's steady state next to a flat face that
 * reflects the share R of each outgoing hop extrapolates to zero at
 * lambda = (1 + R) / ((1 - R) sigma_t) beyond the surface, exactly, for every
 * tau_t. The target is the transport length of the half-space,
 * rs_milne_length(n) / sigma_t (Milne's 0.7104 at n = 1). A staircase of g
 * axis faces per unit of true area conducts g times as much, so each face gets
 *   kappa = (1 - R) / (1 + R) = 1 / (g sigma_t lambda),  T = 2 kappa / (1 + kappa).
 * (Flat face, n = 1: T = 1.169; g = 1.5: 0.968; g = sqrt 3: 0.897.) */
static inline float rs_vacuum_transmit(float n, float g)
{
  const float kappa = 1.0f / (g * rs_milne_length(n));
  return 2.0f * kappa / (1.0f + kappa);
}

/* Per-site lattice parameters from sigma (per h) and n. */
__kernel void rs_lbl_params(__global const float4* fields, __global const float* n,
  __global float4* P0, __global float4* P1, __global float4* P2, rs_lattice_params lat)
{
  const int id = get_global_id(0);
  if (id >= lat.count)
  {
    return;
  }
  __global const float4* sigma_s = rs_field(fields, RS_FIELD_SIGMA_S, lat.dims);
  __global const float4* sigma_a = rs_field(fields, RS_FIELD_SIGMA_A, lat.dims);
  const float3 ss = sigma_s[id].xyz, sa = sigma_a[id].xyz;
  const float3 tau = ss + sa;
  const float3 s = 2.0f * tau / (2.0f + tau);
  const float3 a = exp(-sa);
  float3 w;
  w.x = sa.x > 1e-4f ? (1.0f - a.x) / sa.x : 1.0f - 0.5f * sa.x;
  w.y = sa.y > 1e-4f ? (1.0f - a.y) / sa.y : 1.0f - 0.5f * sa.y;
  w.z = sa.z > 1e-4f ? (1.0f - a.z) / sa.z : 1.0f - 0.5f * sa.z;
  /* n = 0 marks a vacuum site: not part of the lattice. So is a site on or
   * behind the ground plane: light and camera rays stop at the plane, and
   * diffuse light that reaches it lands on it (the escape rays). */
  const int4 r = (int4)(id % lat.dims.x, (id / lat.dims.x) % lat.dims.y,
    id / (lat.dims.x * lat.dims.y), 0);
  const float height = dot(lat.plane.xyz, convert_float3(r.xyz)) + lat.plane.w;
  const int behind = any(lat.plane != (float4)(0.0f)) && !(height > 0.0f);
  const int medium = (tau.x > 0.0f || tau.y > 0.0f || tau.z > 0.0f) && !behind;
  /* An interior site: all 6 neighbours are medium sites inside the grid with
   * the same n, so every hop into it transmits exactly (rs_transmit(n, n) = 1)
   * and none owes; the global step then only gathers (P2.w = 1). */
  int interior = medium;
  for (int i = 0; i < 6 && interior; ++i)
  {
    const int4 q = r + rs_dir(i);
    interior = rs_inside(q, lat.dims) && rs_occupied(fields, q, lat) &&
      n[rs_lin(q.x, q.y, q.z, lat.dims)] == n[id];
  }
  P0[id] = (float4)(s, medium ? n[id] : 0.0f);
  P1[id] = (float4)(a, medium ? rs_vacuum_transmit(n[id], rs_staircase(fields, r, lat)) : 0.0f);
  P2[id] = (float4)(w, interior ? 1.0f : 0.0f);
}

static inline float3 rs_staged(__global const ulong* stage, int id, float inv_scale)
{
  const size_t k = 3 * (size_t)id;
  return (float3)((float)stage[k], (float)stage[k + 1], (float)stage[k + 2]) * inv_scale;
}

/* Spill weights: the marching deposits scattered power into the voxels of
 * the points next to the medium too (sigma_s is interpolated there), which
 * are vacuum for the lattice. Such a point v hands its power to the medium
 * points among its 26 neighbours, in proportion to their sigma_s:
 * spill[v] = sum of sigma_s over those neighbours (per channel). Every corner
 * of a cell that overlaps v's voxel is one of these neighbours, so the sum is
 * positive wherever power was deposited. */
__kernel void rs_lbl_spill_weights(__global const float4* P0, __global const float4* fields,
  __global float4* spill, rs_lattice_params lat)
{
  const int4 dims = lat.dims;
  __global const float4* sigma_s = rs_field(fields, RS_FIELD_SIGMA_S, dims);
  const int4 r = (int4)(get_global_id(0), get_global_id(1), get_global_id(2), 0);
  if (!rs_inside(r, dims))
  {
    return;
  }
  const int id = rs_lin(r.x, r.y, r.z, dims);
  float4 sum = (float4)(0.0f);
  if (P0[id].w == 0.0f)
  {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
          const int4 q = r + (int4)(dx, dy, dz, 0);
          if (rs_inside(q, dims))
          {
            const int qid = rs_lin(q.x, q.y, q.z, dims);
            if (P0[qid].w > 0.0f)
            {
              sum += (float4)(sigma_s[qid].xyz, 0.0f);
            }
          }
        }
  }
  spill[id] = sum;
}

/* Adds the scattered power staged by the transfer (64-bit fixed point) to
 * the lattice's medium sites as post-collision density, 1/6 per direction
 * (isotropic scattering), with what the vacuum points around each site spill
 * to it (see rs_lbl_spill_weights), and to the running total. rs_lbl_clear
 * clears the stage afterwards (neighbours read it here). */
__kernel void rs_lbl_inject(__global const ulong* stage, __global float4* f,
  __global float4* injected, __global const float4* P0, __global const float4* fields,
  __global const float4* spill, rs_lattice_params lat)
{
  const int4 dims = lat.dims;
  __global const float4* sigma_s = rs_field(fields, RS_FIELD_SIGMA_S, dims);
  const float inv_scale = lat.inv_scale;
  const int4 r = (int4)(get_global_id(0), get_global_id(1), get_global_id(2), 0);
  if (!rs_inside(r, dims))
  {
    return;
  }
  const int count = dims.x * dims.y * dims.z;
  const int id = rs_lin(r.x, r.y, r.z, dims);
  if (P0[id].w == 0.0f)
  {
    return;
  }
  float3 S = rs_staged(stage, id, inv_scale);
  const float3 ss = sigma_s[id].xyz;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int4 q = r + (int4)(dx, dy, dz, 0);
        if ((dx || dy || dz) && rs_inside(q, dims))
        {
          const int qid = rs_lin(q.x, q.y, q.z, dims);
          if (P0[qid].w == 0.0f)
          {
            const float3 w = spill[qid].xyz;
            const float3 Sq = rs_staged(stage, qid, inv_scale);
            S.x += w.x > 0.0f ? Sq.x * ss.x / w.x : 0.0f;
            S.y += w.y > 0.0f ? Sq.y * ss.y / w.y : 0.0f;
            S.z += w.z > 0.0f ? Sq.z * ss.z / w.z : 0.0f;
          }
        }
      }
  if (S.x > 0.0f || S.y > 0.0f || S.z > 0.0f)
  {
    const float4 q = (float4)(S / 6.0f, 0.0f);
    for (int i = 0; i < 6; ++i)
    {
      f[(size_t)i * count + id] += q;
    }
    injected[id] += (float4)(S, 0.0f);
  }
}

__kernel void rs_lbl_clear(__global ulong* stage, rs_lattice_params lat)
{
  const size_t id = get_global_id(0);
  if (id < 3 * (size_t)lat.count)
  {
    stage[id] = 0;
  }
}

/* Compensated (Kahan) addition of x into sum with compensation c: the
 * fluence of a site adds up many small increments over thousands of steps. */
static inline void rs_kahan_add(__global float4* sum, __global float4* c, int id, float4 x)
{
  const float4 y = x - c[id];
  const float4 t = sum[id] + y;
  c[id] = (t - sum[id]) - y;
  sum[id] = t;
}

/* Collision at one site; accumulates fluence path and absorption. For
 * tau_t > 2 the matched s exceeds 1 (over-relaxation): a density well above
 * the site's mean would become negative, so s is limited, per channel, to the
 * largest value that keeps every density non-negative,
 * s <= f_max / (f_max - F / 6). The collision conserves sum_i f_i for any s;
 * the limit only acts on strongly directional densities. Returns the s used. */
static inline float4 rs_collide(float4* fi, float4 p0, float4 p1, float4 p2, float4* phi)
{
  const float4 sum = fi[0] + fi[1] + fi[2] + fi[3] + fi[4] + fi[5];
  const float4 fmaxi = fmax(fmax(fmax(fi[0], fi[1]), fmax(fi[2], fi[3])), fmax(fi[4], fi[5]));
  float4 s = (float4)(p0.xyz, 0.0f);
  const float4 excess = fmaxi - sum * (1.0f / 6.0f);
  s = select(s, fmin(s, fmaxi / excess), (s > 1.0f) & (excess > 0.0f));
  const float4 a = (float4)(p1.xyz, 0.0f);
  *phi += (float4)(p2.xyz, 0.0f) * sum;
  const float4 iso = s * sum * (1.0f / 6.0f);
  for (int i = 0; i < 6; ++i)
  {
    fi[i] = fmax(a * (((float4)(1.0f) - s) * fi[i] + iso), (float4)(0.0f));
  }
  return s;
}

/* A vacuum face whose transmission T exceeds 1 (rs_vacuum_transmit) reflects
 * the negative share 1 - T of the outgoing hop into its own direction at the
 * site. That share is owed (owed[i], per direction) and paid after the
 * collision: owed density collides as the site's density does (the s the
 * collision used), so the packet a [(1 - s) d_j + s D / 6], D = sum_i d_i,
 * is taken from the collided densities and w D from the fluence path, for
 * the largest share theta <= 1 (per channel) that leaves every density
 * non-negative; the rest stays owed to the next step. Paid in full this is
 * the linear lattice with the negative reflection; a part paid later is the
 * same packet delayed, which does not change the time-integrated fluence of
 * the linear, time-invariant lattice. */
static inline void rs_pay_vacuum_debt(float4* fi, float4* owed, float4 s, float4 p1, float4 p2, float4* phi)
{
  const float4 D = owed[0] + owed[1] + owed[2] + owed[3] + owed[4] + owed[5];
  if (all(D == (float4)(0.0f)))
  {
    return;
  }
  const float4 a = (float4)(p1.xyz, 0.0f);
  float4 pk[6];
  float4 theta = (float4)(1.0f);
  for (int j = 0; j < 6; ++j)
  {
    pk[j] = a * (((float4)(1.0f) - s) * owed[j] + s * D * (1.0f / 6.0f));
    theta = select(theta, fmin(theta, fi[j] / pk[j]), pk[j] > (float4)(0.0f));
  }
  for (int j = 0; j < 6; ++j)
  {
    fi[j] = fmax(fi[j] - theta * pk[j], (float4)(0.0f));
    owed[j] *= (float4)(1.0f) - theta;
  }
  *phi -= (float4)(p2.xyz, 0.0f) * theta * D;
}

/* One step of the unblocked lattice (the reference: "Global"). f_in and
 * f_out hold 6 arrays of `count` float4 each. */
__kernel void rs_lbl_global_step(__global const float4* f_in, __global float4* f_out,
  __global const float4* P0, __global const float4* P1, __global const float4* P2,
  __global float4* debt, __global float4* phi, __global float4* phi_c, __global float4* dphi,
  __global float4* escaped, __global float4* escaped_c, rs_lattice_params lat)
{
  const int4 dims = lat.dims;
  const int4 r = (int4)(get_global_id(0), get_global_id(1), get_global_id(2), 0);
  if (!rs_inside(r, dims))
  {
    return;
  }
  const int count = dims.x * dims.y * dims.z;
  const int id = rs_lin(r.x, r.y, r.z, dims);
  const float4 p0 = P0[id];
  if (p0.w == 0.0f)
  {
    return; /* vacuum: no density ever (both buffers start at zero) */
  }
  float4 fi[6];
  float4 owed[6]; /* by vacuum faces with T > 1 (rs_pay_vacuum_debt) */
  float4 esc = (float4)(0.0f);
  const float4 p1 = P1[id];
  const float4 p2 = P2[id];
  int owes = 0; /* the directions that owe */
  for (int i = 0; i < 6; ++i)
  {
    owed[i] = (float4)(0.0f);
  }
  /* An interior site (p2.w): every hop transmits exactly and nothing owes,
   * so streaming is a gather, with the same result as the general rule. */
  for (int i = 0; i < 6 && p2.w != 0.0f; ++i)
  {
    const int4 src = r - rs_dir(i);
    fi[i] = f_in[(size_t)i * count + rs_lin(src.x, src.y, src.z, dims)];
  }
  for (int i = 0; i < 6 && p2.w == 0.0f; ++i)
  {
    const int4 src = r - rs_dir(i);
    const float4 own = f_in[(size_t)(i ^ 1) * count + id]; /* heading to src */
    const int sid = rs_inside(src, dims) ? rs_lin(src.x, src.y, src.z, dims) : 0;
    const float nsrc = rs_inside(src, dims) ? P0[sid].w : 0.0f;
    if (nsrc > 0.0f)
    {
      /* The negative reflected share of a hop up an index step (t_out > 1)
       * is owed, per site and direction, and paid from what arrives in that
       * direction: the densities stay non-negative, and the link conserves
       * f_src + own once the debt is paid. */
      const float t_out = rs_transmit(p0.w, nsrc);
      const float4 raw = rs_transmit(nsrc, p0.w) * f_in[(size_t)i * count + sid] +
        (1.0f - fmin(t_out, 1.0f)) * own;
      fi[i] = raw;
      if (t_out > 1.0f) /* only hops up a step owe: the debt is read there only */
      {
        const float4 owed = debt[(size_t)i * count + id] + (t_out - 1.0f) * own;
        const float4 pay = fmin(raw, owed);
        fi[i] = raw - pay;
        debt[(size_t)i * count + id] = owed - pay;
      }
    }
    else
    {
      const float t = rs_wall(i, src, dims) ? 0.0f : p1.w;
      fi[i] = fmax(1.0f - t, 0.0f) * own;
      esc += t * own;
      if (t > 1.0f)
      {
        owed[i] = debt[(size_t)i * count + id] + (t - 1.0f) * own;
        owes |= 1 << i;
      }
    }
  }
  float4 ph = (float4)(0.0f);
  const float4 s = rs_collide(fi, p0, p1, p2, &ph);
  rs_pay_vacuum_debt(fi, owed, s, p1, p2, &ph);
  for (int i = 0; i < 6; ++i)
  {
    f_out[(size_t)i * count + id] = fi[i];
    if (owes & (1 << i))
    {
      debt[(size_t)i * count + id] = owed[i];
    }
  }
  rs_kahan_add(phi, phi_c, id, ph);
  dphi[id] += ph; /* this launch's increment, for the convergence test */
  if (any(esc != (float4)(0.0f))) /* only sites next to vacuum lose density */
  {
    rs_kahan_add(escaped, escaped_c, id, esc);
  }
}

/*
 * RS_STEPS steps of the blocked lattice: one work-group of b^3 work items per
 * block, the block's densities in local memory (6 b^3 float4). Density that
 * crosses a block face during the launch is summed per face site into the
 * interface buffer (6 b^2 float4 per block); the neighbour adds it at the
 * start of its next launch. The interface has two halves, read (iface_in) and
 * written (iface_out) alternately by launch, so no location is read and
 * written in the same launch. Delaying density does not change the
 * time-integrated fluence of this linear, time-invariant lattice, so the
 * converged result equals the global lattice's.
 * Interface layout: [block][face i = direction leaving][b^2 face sites].
 */
/* Whether the local coordinates q lie inside a block of RS_B^3 sites. */
static inline int rs_in_block(int4 q)
{
  return q.x >= 0 && q.y >= 0 && q.z >= 0 && q.x < RS_B && q.y < RS_B && q.z < RS_B;
}

/* The density that block site l sent across the block's faces during the
 * launch (out, per direction; only face sites have any), into the
 * interface buffer. */
static inline void rs_store_face_sums(__global float4* iface_out, int block, int4 l, const float4* out)
{
  for (int j = 0; j < 6; ++j)
  {
    if (!rs_in_block(l + rs_dir(j)))
    {
      iface_out[((size_t)block * 6 + j) * (RS_B * RS_B) + rs_face_site(j, l)] = out[j];
    }
  }
}

__kernel __attribute__((reqd_work_group_size(RS_B3, 1, 1))) void rs_lbl_block(
  __global float4* f, __global const float4* P0, __global const float4* P1,
  __global const float4* P2, __global const float4* iface_in, __global float4* iface_out,
  __global float4* debt_g, __global float4* phi, __global float4* phi_c, __global float4* dphi,
  __global float4* escaped, __global float4* escaped_c, rs_lattice_params lat)
{
  const int4 dims = lat.dims;
  const int4 nb = lat.blocks;
  __local float4 fl[6 * RS_B3];
  const int lid = get_local_id(0);
  const int block = get_group_id(0);
  const int4 bi = (int4)(block % nb.x, (block / nb.x) % nb.y, block / (nb.x * nb.y), 0);
  const int4 l = (int4)(lid % RS_B, (lid / RS_B) % RS_B, lid / (RS_B * RS_B), 0);
  const int4 r = bi * RS_B + l;
  const int count = dims.x * dims.y * dims.z;
  const int id = rs_inside(r, dims) ? rs_lin(r.x, r.y, r.z, dims) : 0;
  const int active = rs_inside(r, dims) && P0[id].w > 0.0f; /* a medium site */

  float4 p0 = (float4)(0.0f, 0.0f, 0.0f, 1.0f), p1 = (float4)(1.0f), p2 = (float4)(0.0f);
  float nsrc[6], tsrc[6], town[6];
  float4 debt[6];    /* owed by hops up an index step (see the steps below) */
  float4 owed[6];    /* owed by vacuum faces with T > 1 (rs_pay_vacuum_debt) */
  float4 arrival[6]; /* arriving across block faces, per step */
  /* Over-relaxing sites (s > 1) and sites that owe to a vacuum face
   * (rs_pay_vacuum_debt) receive what crosses a block face in equal shares
   * over the launch's steps, the others all at its first step. */
  int spread = active && (P0[id].x > 1.0f || P0[id].y > 1.0f || P0[id].z > 1.0f);
  int srcKind[6]; /* 0: in block, 1: other block, 2: outside the grid */
  int srcLocal[6];
  if (active)
  {
    p0 = P0[id];
    p1 = P1[id];
    p2 = P2[id];
  }
  /* Inactive sites hold zero densities, so that no lane reads undefined local memory. */
  for (int i = 0; i < 6; ++i)
  {
    fl[i * RS_B3 + lid] = active ? f[(size_t)i * count + id] : (float4)(0.0f);
  }
  for (int i = 0; i < 6; ++i)
  {
    const int4 c = rs_dir(i);
    const int4 src = r - c;
    const int4 ls = l - c;
    srcLocal[i] = 0;
    nsrc[i] = rs_inside(src, dims) ? P0[rs_lin(src.x, src.y, src.z, dims)].w : 0.0f;
    if (nsrc[i] == 0.0f)
    {
      srcKind[i] = 2; /* vacuum: outside the grid or an empty voxel */
      nsrc[i] = 1.0f;
    }
    else
    {
      const int inBlock = rs_in_block(ls);
      srcKind[i] = inBlock ? 0 : 1;
      srcLocal[i] = inBlock ? ls.x + RS_B * (ls.y + RS_B * ls.z) : 0;
    }
    debt[i] = (float4)(0.0f);
    owed[i] = (float4)(0.0f);
    arrival[i] = (float4)(0.0f);
    if (active && srcKind[i] == 1)
    {
      const int4 nbk = bi - c;
      const int nblock = nbk.x + nb.x * (nbk.y + nb.y * nbk.z);
      arrival[i] = iface_in[((size_t)nblock * 6 + i) * (RS_B * RS_B) + rs_face_site(i, l)];
    }
    tsrc[i] = rs_transmit(nsrc[i], p0.w); /* hop src -> r */
    town[i] = srcKind[i] != 2 ? rs_transmit(p0.w, nsrc[i]) /* r -> src */
      : rs_wall(i, src, dims) ? 0.0f : p1.w;
    if (active && srcKind[i] != 2 && town[i] > 1.0f) /* only hops up a step owe */
    {
      debt[i] = debt_g[(size_t)i * count + id];
    }
    if (active && srcKind[i] == 2 && town[i] > 1.0f)
    {
      owed[i] = debt_g[(size_t)i * count + id];
      spread = 1;
    }
  }
  for (int i = 0; i < 6; ++i)
  {
    arrival[i] *= spread ? 1.0f / RS_STEPS : 1.0f;
  }
  barrier(CLK_LOCAL_MEM_FENCE);

  float4 ph = (float4)(0.0f), esc = (float4)(0.0f);
  float4 out[6];
  for (int i = 0; i < 6; ++i)
  {
    out[i] = (float4)(0.0f);
  }
  for (int step = 0; step < RS_STEPS; ++step)
  {
    float4 fi[6];
    for (int i = 0; i < 6; ++i)
    {
      /* f*_(i^1)(r) heads to r - c_i (the source side of direction i). */
      const float4 own = fl[(i ^ 1) * RS_B3 + lid];
      float4 in = (float4)(0.0f);
      if (srcKind[i] == 0)
      {
        in = tsrc[i] * fl[i * RS_B3 + srcLocal[i]];
      }
      else if (srcKind[i] == 1)
      {
        /* Our own density towards the other block leaves through the face. */
        out[i ^ 1] += town[i] * own;
        /* What the neighbour sent during its last launch arrives now, at an
         * over-relaxing site during this launch in equal shares per step
         * (arrival, read before the steps). Any delay leaves the
         * time-integrated fluence of the linear lattice unchanged; spreading
         * keeps the densities as isotropic as the unblocked lattice's, so
         * that the collision's positivity limit does not act on a launch's
         * worth of density at once. Elsewhere spreading would only slow the
         * diffusion across block faces (by about 40% more steps). */
        in = (spread || step == 0) ? arrival[i] : (float4)(0.0f);
      }
      if (srcKind[i] != 2)
      {
        /* The negative reflected share of a hop up an index step
         * (town > 1) is owed and paid from what arrives in that direction,
         * as in rs_lbl_global_step. */
        debt[i] += fmax(town[i] - 1.0f, 0.0f) * own;
        const float4 raw = in + (1.0f - fmin(town[i], 1.0f)) * own;
        const float4 pay = fmin(raw, debt[i]);
        debt[i] -= pay;
        fi[i] = raw - pay;
        continue;
      }
      esc += town[i] * own;
      fi[i] = in + fmax(1.0f - town[i], 0.0f) * own;
      owed[i] += fmax(town[i] - 1.0f, 0.0f) * own;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    if (active)
    {
      const float4 s = rs_collide(fi, p0, p1, p2, &ph);
      rs_pay_vacuum_debt(fi, owed, s, p1, p2, &ph);
    }
    for (int i = 0; i < 6; ++i)
    {
      fl[i * RS_B3 + lid] = active ? fi[i] : (float4)(0.0f);
    }
    barrier(CLK_LOCAL_MEM_FENCE);
  }

  if (!active)
  {
    return;
  }
  for (int i = 0; i < 6; ++i)
  {
    f[(size_t)i * count + id] = fl[i * RS_B3 + lid];
  }
  for (int i = 0; i < 6; ++i)
  {
    if (town[i] > 1.0f)
    {
      debt_g[(size_t)i * count + id] = srcKind[i] == 2 ? owed[i] : debt[i];
    }
  }
  rs_store_face_sums(iface_out, block, l, out);
  rs_kahan_add(phi, phi_c, id, ph);
  dphi[id] = ph; /* this launch's increment, for the convergence test */
  if (any(esc != (float4)(0.0f))) /* only sites next to vacuum lose density */
  {
    rs_kahan_add(escaped, escaped_c, id, esc);
  }
}

/* The share of [0, count) a work-item of a reduction visits: (begin, end,
 * stride). On a GPU (RS_CONTIGUOUS_SHARES 0) the items stride through the
 * range together, so that neighbours read neighbouring elements; a CPU device
 * runs a group's items one after another, and there each item takes one
 * contiguous run, which streams through memory instead of touching a new
 * cache line at every element. */
#ifndef RS_CONTIGUOUS_SHARES
#define RS_CONTIGUOUS_SHARES 0
#endif
static inline int3 rs_share(int count)
{
  const int gid = get_global_id(0), size = get_global_size(0);
  if (RS_CONTIGUOUS_SHARES)
  {
    const int chunk = (count + size - 1) / size;
    const int begin = min(gid * chunk, count);
    return (int3)(begin, min(begin + chunk, count), 1);
  }
  return (int3)(gid, count, size);
}

/* A reduction's partial sums: work-item g writes its m running sums, less
 * their Kahan compensations, to out[m g + j]; the host adds them in double
 * precision, so the totals hardly depend on the order the items summed in. */
static inline void rs_item_sums(const float4* acc, const float4* cmp, int m, __global float4* out)
{
  const size_t g = get_global_id(0);
  for (int j = 0; j < m; ++j)
  {
    out[(size_t)m * g + j] = acc[j] - cmp[j];
  }
}

/* Sums, per channel, the accumulated fluence (sums[2 g]) and the last
 * launch's increment (sums[2 g + 1]) of the monitored sites, for the
 * convergence test: work-item g reduces a share of the sites. */
__kernel void rs_lbl_monitor(__global const float4* phi, __global const float4* dphi,
  __global const int* sites, __global float4* sums, rs_lattice_params lat)
{
  const int nsites = lat.num_sites;
  float4 acc = (float4)(0.0f), dacc = (float4)(0.0f);
  const int3 share = rs_share(nsites);
  for (int k = share.x; k < share.y; k += share.z)
  {
    acc += phi[sites[k]];
    dacc += dphi[sites[k]];
  }
  const float4 total[2] = { acc, dacc }, none[2] = { (float4)(0.0f), (float4)(0.0f) };
  rs_item_sums(total, none, 2, sums);
}

/*
 * Extrapolation of the lattice's tail (a minimal polynomial extrapolation of
 * the linear iteration; Documentation/lattice-boltzmann.md, "Convergence").
 * Without new injection one launch is a fixed linear map, so late in the
 * iteration the fluence increments of successive launches, d_k(r), obey
 * d_(k+1) = sum_i p_i d_(k+1-i) with common coefficients (the few slowest
 * modes'); the host fits p by least squares over all sites from the Gram
 * sums below, and the tail still to come, sum_(n>k) d_n, is then a weighted
 * sum sum_j w_j d_(k-j) of the last increments. The same weights apply to
 * the escape increments (any linear tally of the state obeys the same
 * recurrence), and both are scaled so that what they hand on equals the
 * density still in the lattice, which is then emptied: the budget stays
 * closed whatever the fit's error.
 */
static inline void rs_kahan_local(float4* sum, float4* c, float4 x)
{
  const float4 y = x - *c;
  const float4 t = *sum + y;
  *c = (t - *sum) - y;
  *sum = t;
}

/* Work-item sums, per channel, of the newest launch's increment d0 against
 * itself and the two before (d1, d2), of phi^2, and of the newest launch's
 * absorbed and escaped power:
 * sums[6 g + j] = (d0.d0, d0.d1, d0.d2, phi.phi, absorbed, escaped). */
#define RS_TAIL_MOMENTS 6
__kernel void rs_lbl_tail_moments(__global const float4* d0, __global const float4* d1,
  __global const float4* d2, __global const float4* phi, __global const float4* P1,
  __global const float4* P2, __global const float4* escaped,
  __global const float4* escaped_before, __global float4* sums, rs_lattice_params lat)
{
  const int count = lat.count;
  float4 acc[RS_TAIL_MOMENTS], cmp[RS_TAIL_MOMENTS];
  for (int j = 0; j < RS_TAIL_MOMENTS; ++j)
  {
    acc[j] = cmp[j] = (float4)(0.0f);
  }
  const int3 share = rs_share(count);
  for (int k = share.x; k < share.y; k += share.z)
  {
    const float4 x = d0[k];
    rs_kahan_local(&acc[0], &cmp[0], x * x);
    rs_kahan_local(&acc[1], &cmp[1], x * d1[k]);
    rs_kahan_local(&acc[2], &cmp[2], x * d2[k]);
    const float4 p = phi[k];
    rs_kahan_local(&acc[3], &cmp[3], p * p);
    /* absorbed = (1 - a) / w times the path (rs_collide) */
    const float4 a = P1[k], w = P2[k];
    rs_kahan_local(&acc[4], &cmp[4], (float4)(((1.0f - a.xyz) / w.xyz) * x.xyz, 0.0f));
    rs_kahan_local(&acc[5], &cmp[5], escaped[k] - escaped_before[k]);
  }
  rs_item_sums(acc, cmp, RS_TAIL_MOMENTS, sums);
}

/* Work-item sums of the density still in the lattice, per channel:
 * directional densities and block interfaces, minus the debts. */
__kernel void rs_lbl_content(__global const float4* f, __global const float4* debt,
  __global const float4* iface, int n_iface, __global float4* sums, rs_lattice_params lat)
{
  const int count = lat.count;
  float4 R = (float4)(0.0f), Rc = (float4)(0.0f);
  const int3 share = rs_share(count);
  for (int k = share.x; k < share.y; k += share.z)
  {
    float4 content = (float4)(0.0f);
    for (int i = 0; i < 6; ++i)
    {
      content += f[(size_t)i * count + k] - debt[(size_t)i * count + k];
    }
    rs_kahan_local(&R, &Rc, content);
  }
  const int3 iface_share = rs_share(n_iface);
  for (int k = iface_share.x; k < iface_share.y; k += iface_share.z)
  {
    rs_kahan_local(&R, &Rc, iface[k]);
  }
  rs_item_sums(&R, &Rc, 1, sums);
}

/* Adds the tail, per channel w0 and w1 times the increments of the last two
 * launches (d0 the newest; escape increments from the snapshots e0, e1 of
 * the escaped tally taken before each of them), and empties the lattice's
 * densities and debts (the host clears the interfaces). */
__kernel void rs_lbl_tail_apply(__global float4* f, __global float4* debt, __global float4* phi,
  __global float4* phi_c, __global const float4* d0, __global const float4* d1,
  __global float4* escaped, __global float4* escaped_c, __global const float4* e0,
  __global const float4* e1, float4 w0, float4 w1, rs_lattice_params lat)
{
  const int count = lat.count;
  const int id = get_global_id(0);
  if (id >= count)
  {
    return;
  }
  const float4 dp = w0 * d0[id] + w1 * d1[id];
  if (any(dp != (float4)(0.0f)))
  {
    rs_kahan_add(phi, phi_c, id, dp);
  }
  const float4 now = escaped[id], s0 = e0[id], s1 = e1[id];
  const float4 de = w0 * (now - s0) + w1 * (s0 - s1);
  if (any(de != (float4)(0.0f)))
  {
    rs_kahan_add(escaped, escaped_c, id, de);
  }
  for (int i = 0; i < 6; ++i)
  {
    f[(size_t)i * count + id] = (float4)(0.0f);
    debt[(size_t)i * count + id] = (float4)(0.0f);
  }
}

/* Work-item sums, per channel, of (c0 d0 + c1 d1 + c2 d2)^2: the squared
 * norm of a combination of the last launches' increments (the change of the
 * extrapolated result), formed per site so that no cancellation between
 * large sums limits its precision. */
__kernel void rs_lbl_tail_change(__global const float4* d0, __global const float4* d1,
  __global const float4* d2, float4 c0, float4 c1, float4 c2, __global float4* sums,
  rs_lattice_params lat)
{
  const int count = lat.count;
  float4 acc = (float4)(0.0f), cmp = (float4)(0.0f);
  const int3 share = rs_share(count);
  for (int k = share.x; k < share.y; k += share.z)
  {
    const float4 v = c0 * d0[k] + c1 * d1[k] + c2 * d2[k];
    rs_kahan_local(&acc, &cmp, v * v);
  }
  rs_item_sums(&acc, &cmp, 1, sums);
}
