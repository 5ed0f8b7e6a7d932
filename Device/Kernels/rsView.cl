/*
 * The view pass (the paper's Sec. III-D) and the unobstructed light on the
 * ground plane's deposit map. Needs rsDeviceTypes.h and rsCommon.cl before
 * it; compile-time constants (-D) as rsMarch.cl: RS_STEP, RS_BRICK,
 * RS_MAX_PIECES.
 */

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
 * (world unit^2 sr). view holds the camera, plane and environment frame, lights
 * the lights (rsDeviceTypes.h).
 */
#define RS_PI 3.14159265358979f
/* The camera rays' opacity cut (the host defines it as the light rays'
 * roulette threshold, MarchPass::KernelDefines). */
#ifndef RS_ROULETTE
#define RS_ROULETTE 1e-4f
#endif

/* Entry and exit parameters of the line o + t d through the box [lo, hi]. */
static inline int rs_slab(float3 o, float3 d, float3 lo, float3 hi, float* t0, float* t1)
{
  return rs_slab_range(o, d, lo, hi, -FLT_MAX, FLT_MAX, t0, t1);
}

/* Distance along (o, d) to the plane's front side, or -1 (none, or its back). */
static inline float rs_plane_hit(float3 o, float3 d, __global const rs_view_params* view, int* front)
{
  const float4 po = view->plane_o;
  const float3 n = view->plane_n.xyz;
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
static inline float3 rs_plane_direct(float3 p, __global const rs_view_params* view,
  __global const rs_light* lights, int count, float3 box_hi)
{
  const float3 n = view->plane_n.xyz;
  const float h = view->plane_map.w;
  float3 E = (float3)(0.0f);
  for (int i = 0; i < count; ++i)
  {
    __global const rs_light* L = lights + i;
    const float3 strength = L->strength.xyz;
    float t0, t1;
    if (L->type == RS_LIGHT_DIRECTIONAL)
    {
      /* directional: irradiance across the beam, travelling along its direction */
      const float3 l = L->direction.xyz;
      const float c = -dot(l, n);
      if (c > 0.0f && !(rs_slab(p, -l, (float3)(0.0f), box_hi, &t0, &t1) && t1 > 0.0f))
      {
        E += strength * c;
      }
    }
    else
    {
      /* point or spot: radiant intensity, 1 / r^2 in world units */
      const float3 w = L->position.xyz - p;
      const float r = length(w);
      const float3 wl = w / r;
      const float c = dot(wl, n);
      if (c <= 0.0f || (L->type == RS_LIGHT_SPOT && dot(-wl, L->direction.xyz) < L->cos_cone))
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
static inline float3 rs_plane_irradiance(float3 p, __global const rs_view_params* view,
  __global const rs_light* lights, __global const float4* plane_E, int4 counts, float3 box_hi)
{
  const float3 rel = p - view->plane_o.xyz;
  const float4 map = view->plane_map;
  const float a = (dot(rel, view->plane_u.xyz) - map.x) / map.z - 0.5f;
  const float b = (dot(rel, view->plane_v.xyz) - map.y) / map.z - 0.5f;
  if (counts.x > 1 && counts.y > 1 && a >= 0.0f && b >= 0.0f && a <= (float)(counts.x - 1) &&
    b <= (float)(counts.y - 1))
  {
    const int a0 = min((int)a, counts.x - 2), b0 = min((int)b, counts.y - 2);
    const float ta = a - (float)a0, tb = b - (float)b0;
    const int i = a0 + counts.x * b0;
    return mix(mix(plane_E[i].xyz, plane_E[i + 1].xyz, ta),
      mix(plane_E[i + counts.x].xyz, plane_E[i + counts.x + 1].xyz, ta), tb);
  }
  return rs_plane_direct(p, view, lights, counts.z, box_hi);
}

/* Adds to each texel of the deposit map the unobstructed irradiance blurred
 * by the deposits' bilinear splat (a tent of one texel each way, by the
 * midpoint rule on 4 x 4 cells of half a texel). */
__kernel void rs_plane_direct_map(__global float4* plane_E, __global const rs_view_params* view,
  __global const rs_light* lights, rs_view_image img, rs_volume vol)
{
  const int4 counts = img.counts;
  const int a = get_global_id(0), b = get_global_id(1);
  if (a >= counts.x || b >= counts.y)
  {
    return;
  }
  const int4 cd = rs_cell_dims(rs_padded_dims(vol.dims, vol.pad));
  const float3 box_hi = convert_float3(cd.xyz) * vol.spacing.xyz;
  const float4 map = view->plane_map;
  const float3 U = view->plane_u.xyz, V = view->plane_v.xyz;
  const float3 centre = view->plane_o.xyz + (map.x + ((float)a + 0.5f) * map.z) * U +
    (map.y + ((float)b + 0.5f) * map.z) * V;
  const float s[4] = { -0.75f, -0.25f, 0.25f, 0.75f };
  const float w[4] = { 0.125f, 0.375f, 0.375f, 0.125f };
  float3 E = (float3)(0.0f);
  for (int j = 0; j < 4; ++j)
  {
    for (int i = 0; i < 4; ++i)
    {
      const float3 p = centre + map.z * (s[i] * U + s[j] * V);
      E += (w[i] * w[j]) * rs_plane_direct(p, view, lights, counts.z, box_hi);
    }
  }
  plane_E[a + counts.x * b] += (float4)(E, 0.0f);
}

/* Radiance of the environment towards d (bilinear, wrapping in u). */
static inline float3 rs_environment(float3 d, __global const rs_view_params* view, __global const float4* env,
  int2 env_dims)
{
  if (view->env_up.w <= 0.0f)
  {
    return (float3)(0.0f);
  }
  const float W = (float)env_dims.x, H = (float)env_dims.y;
  const float u =
    0.5f + atan2(dot(d, view->env_right.xyz), dot(d, view->env_fwd.xyz)) / (2.0f * RS_PI);
  const float v = 0.5f + asin(clamp(dot(d, view->env_up.xyz), -1.0f, 1.0f)) / RS_PI;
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
static inline uint rs_hash(uint x)
{
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

/* What a camera ray leaving the volume at o along d with transmittance T
 * sees, added to Lb: the ground plane's front at distance tp (> 0; front: its
 * lit side), Lambertian and checkered, or else the environment. */
static inline void rs_shade_exit(float3 o, float3 d, float tp, int front, float3 T, float3* Lb,
  __global const rs_view_params* view, __global const rs_light* lights,
  __global const float4* plane_E, int4 counts, float3 pad_hi, __global const float4* env,
  int2 env_dims)
{
  if (fmax(T.x, fmax(T.y, T.z)) > 0.0f)
  {
    if (tp > 0.0f)
    {
      if (front)
      {
        const float3 p = o + tp * d;
        float3 albedo = view->albedo.xyz;
        if (view->plane_n.w > 0.0f)
        {
          const float3 rel = p - view->plane_o.xyz;
          const float size = view->plane_u.w;
          const int ia = (int)floor(dot(rel, view->plane_u.xyz) / size);
          const int ib = (int)floor(dot(rel, view->plane_v.xyz) / size);
          if ((ia + ib) & 1)
          {
            albedo *= view->plane_v.w;
          }
        }
        *Lb += T * (albedo / RS_PI) * rs_plane_irradiance(p, view, lights, plane_E, counts, pad_hi);
      }
      /* the plane's back is black */
    }
    else
    {
      *Lb += T * rs_environment(d, view, env, env_dims);
    }
  }
}

/* Camera ray of sample k of pixel (i, j): through the pixel's centre with one
 * sample, else at an R2 sequence offset rotated per pixel by (r1, r2). */
/* The view pass's fields per material point, in kernel units (per h):
 * sigma_t = sigma_s + sigma_a and the in-scattering source
 * S = sigma_s phi / (4 pi n^2), from the material fields (coefficients per
 * h), the unsmoothed index n and the irradiance phi (3 floats per point). */
__kernel void rs_view_fields(__global const float4* fields, __global const float* n,
  __global const float* irradiance, __global float4* sigma_t, __global float4* source, int4 dims)
{
  const size_t i = get_global_id(0);
  if (i >= (size_t)dims.x * (size_t)dims.y * (size_t)dims.z)
  {
    return;
  }
  const float3 ss = rs_field(fields, RS_FIELD_SIGMA_S, dims)[i].xyz;
  const float3 sa = rs_field(fields, RS_FIELD_SIGMA_A, dims)[i].xyz;
  const float3 phi = (float3)(irradiance[3 * i], irradiance[3 * i + 1], irradiance[3 * i + 2]);
  const float k = 1.0f / (4.0f * M_PI_F * n[i] * n[i]);
  sigma_t[i] = (float4)(ss + sa, 0.0f);
  source[i] = (float4)(k * ss * phi, 0.0f);
}

/* Sample k of pixel (i, j) of an image of `total` samples per pixel: the
 * pixel's centre for one sample, else an R2 sequence over the pixel from the
 * pixel's random offset (r1, r2), so that samples [a, b) of one launch are
 * the same rays in any split into launches. */
static inline void rs_camera_ray(__global const rs_view_params* view, int4 image, int total, int i,
  int j, int k, float r1, float r2, float3* o, float3* d)
{
  const float4 cp = view->cam_pos, cf = view->cam_fwd;
  const float4 cr = view->cam_right, cu = view->cam_up;
  float ox = 0.5f, oy = 0.5f;
  if (total > 1)
  {
    ox = r1 + 0.7548776662f * (float)k;
    oy = r2 + 0.5698402910f * (float)k;
    ox -= floor(ox);
    oy -= floor(oy);
  }
  const float sx = (2.0f * ((float)i + ox) / (float)image.x - 1.0f) * cu.w;
  const float sy = 2.0f * ((float)j + oy) / (float)image.y - 1.0f;
  if (cp.w > 0.0f)
  {
    *o = cp.xyz + cr.w * (sx * cr.xyz + sy * cu.xyz);
    *d = cf.xyz;
  }
  else
  {
    *o = cp.xyz;
    *d = normalize(cf.xyz + cf.w * (sx * cr.xyz + sy * cu.xyz));
  }
}

__kernel void rs_view(__global const float4* grad_n, __global const float4* sigma_t,
  __global const float4* source, __global const uchar* cell_occ, __global const uchar* brick_occ,
  __global const float4* plane_E, __global const float4* env, __global const rs_view_params* view,
  __global const rs_light* lights, __global float4* radiance, __global float4* transmit,
  __global float4* exit_dir, __global uint* steps_out, rs_volume vol, rs_view_image img)
{
  const int4 image = img.image, counts = img.counts;
  const int2 env_dims = img.env_dims;
  const int row0 = img.row0, rows = img.rows;
  const int i = get_global_id(0);
  const int j = row0 + (int)get_global_id(1);
  if (i >= image.x || j >= row0 + rows || j >= image.y)
  {
    return;
  }
  const int4 dims = vol.dims;
  const int pad = vol.pad;
  const float4 spacing = vol.spacing;
  const int4 pd = rs_padded_dims(dims, pad);
  const int4 cd = rs_cell_dims(pd);
  const int4 bd = rs_brick_dims(cd);
  const float3 s = spacing.xyz;
  const float3 inv_s = (float3)(1.0f) / s;
  const float3 pad_hi = convert_float3(cd.xyz) * s;
  const float3 mat_lo = (float3)((float)pad) * s;
  const float3 mat_hi = (convert_float3(dims.xyz) + (float)(pad - 1)) * s;
  const int max_steps = vol.max_steps;

  const int spp = image.z;
  const uint pixel = (uint)i + (uint)image.x * (uint)j;
  const uint h0 = rs_hash(pixel ^ rs_hash((uint)image.w));
  const float r1 = (float)(h0 >> 8) * (1.0f / 16777216.0f);
  const float r2 = (float)(rs_hash(h0) >> 8) * (1.0f / 16777216.0f);

  float3 L_sum = (float3)(0.0f), T_sum = (float3)(0.0f), d_sum = (float3)(0.0f);
  uint nsteps = 0;
  for (int k = 0; k < spp; ++k)
  {
    float3 o, d;
    rs_camera_ray(view, image, img.total_samples, i, j, img.first_sample + k, r1, r2, &o, &d);

    float3 Lb = (float3)(0.0f); /* basic radiance L / n^2 gathered so far */
    float3 T = (float3)(1.0f);
    float n_cam2 = 1.0f;
    int front = 0;
    float tp = rs_plane_hit(o, d, view, &front);
    float tb0, tb1;
    int on_plane = 0; /* the ray ended on the plane inside the padded box */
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
        const float3 dir = normalize(v);
        float3 x1;
        uchar cell;
        const int empty = rs_skip_empty(x, dir, c, cd, bd, s, brick_occ, cell_occ, &x1, &cell);
        if (!empty)
        {
          x1 = rs_step(x, &v, cell, grad_n, inv_s, pd); /* as for the light rays */
          ++nsteps;
        }
        /* A ground plane inside the padded box: the ray ends on it. */
        float tcut = 1.0f;
        const int cut = rs_plane_cut(x, x1, view->plane_o, view->plane_n.xyz, &tcut);
        /* An empty cell or brick has sigma_t = 0 and S = 0 at all its corners
         * (the occupancy is dilated from the medium), so its pieces would add
         * exactly nothing (T *= exp(0), Lb += T * 0): they are not sampled. */
        float t0, t1;
        if (!empty && rs_clip(x, x1, mat_lo, mat_hi, &t0, &t1) && t0 < tcut)
        {
          t1 = fmin(t1, tcut);
          /* Pieces between the grid planes, where the trilinear fields are
           * smooth, so that the midpoint samples do not straddle a kink. */
          const float L = length(x1 - x);
          const float3 ua = x * inv_s - (float)pad;
          const float3 du = x1 * inv_s - (float)pad - ua;
          float t = t0;
          for (int piece = 0; piece < RS_MAX_PIECES && t < t1; ++piece)
          {
            float tn, l;
            float3 um;
            rs_piece(ua, du, t, t1, L, 0.0f, piece == RS_MAX_PIECES - 1, &tn, &l, &um);
            if (l > 0.0f)
            {
              const float3 st = rs_trilinear(sigma_t, um, dims).xyz;
              const float3 S = rs_trilinear(source, um, dims).xyz;
              const float3 Tp = exp(-st * l);
              Lb += T * S * rs_piece_path(st, l, Tp);
              T *= Tp;
            }
            t = tn;
          }
        }
        if (cut)
        {
          on_plane = 1;
          d = normalize(x1 - x);
          tp = tcut * length(x1 - x);
          front = 1;
          o = x;
          break;
        }
        x = x1;
        /* Opaque enough: below RS_ROULETTE (1e-4, the light rays' roulette
         * threshold) of transmittance, what lies behind adds at most that
         * fraction of the radiance it would have unattenuated, and is left out. */
        if (fmax(T.x, fmax(T.y, T.z)) < RS_ROULETTE)
        {
          T = (float3)(0.0f);
          break;
        }
      }
      if (!on_plane)
      {
        o = x;
        d = normalize(v);
        tp = rs_plane_hit(o, d, view, &front);
      }
    }
    rs_shade_exit(o, d, tp, front, T, &Lb, view, lights, plane_E, counts, pad_hi, env, env_dims);
    L_sum += n_cam2 * Lb;
    T_sum += T;
    d_sum += d;
  }
  const float inv = 1.0f / (float)spp;
  const size_t out = (size_t)pixel;
  radiance[out] = (float4)(L_sum * inv, 0.0f);
  transmit[out] = (float4)(T_sum * inv, 0.0f);
  if (img.want_exit)
  {
    exit_dir[out] = (float4)(d_sum * inv, 0.0f);
  }
  steps_out[out] = nsteps;
}
