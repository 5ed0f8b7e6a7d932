/*
 * Types shared by the host (C++) and the kernels (OpenCL C 1.2): the kernels'
 * parameter blocks, ray states and flags, light types. The host compiles this
 * header with the OpenCL API types (cl_float4, ...), the device with the
 * OpenCL C types (float4, ...); the program source starts with it.
 *
 * Layout rules (the same on NVIDIA, AMD, Intel and PoCL): 16-byte vector
 * members first, then 8-byte, then 4-byte scalars; no bool, size_t or
 * pointers; explicit padding to a multiple of 16 bytes. The test
 * RefractiveScatteringDevice-TestDeviceTypesLayout compares sizes and offsets
 * on both sides.
 */
#ifndef rsDeviceTypes_h
#define rsDeviceTypes_h

#ifdef __OPENCL_VERSION__
typedef float4 rs_float4;
typedef int4 rs_int4;
typedef int2 rs_int2;
typedef float rs_float;
typedef int rs_int;
typedef uint rs_uint;
#else
#include <CL/cl_platform.h>
typedef cl_float4 rs_float4;
typedef cl_int4 rs_int4;
typedef cl_int2 rs_int2;
typedef cl_float rs_float;
typedef cl_int rs_int;
typedef cl_uint rs_uint;
#endif

/* State of a light ray (ray_meta.y). */
enum rs_ray_state
{
  RS_ALIVE = 0,
  RS_ESCAPED = 1,
  RS_KILLED = 2,
  RS_CAPPED = 3 /* hit the step limit: its power stays "in flight" */
};

/* Flags of a light ray (ray_meta.w). */
enum rs_ray_flag
{
  RS_FLAG_ENTERED = 1, /* has entered the material box */
  RS_FLAG_INIT_V = 2   /* v holds a unit direction: scale it by n at x */
};

/* Light types of rs_light.type. */
enum rs_light_type
{
  RS_LIGHT_DIRECTIONAL = 0,
  RS_LIGHT_POINT = 1,
  RS_LIGHT_SPOT = 2
};

/* The prepared volume's geometry, in kernel units (h, from the padded origin). */
typedef struct
{
  rs_float4 spacing; /* xyz: grid spacing / h */
  rs_int4 dims;      /* xyz: material points */
  rs_int pad;        /* vacuum points around the material grid on each side */
  rs_int max_steps;  /* ray-equation steps per ray at most */
  rs_int pad_[2];
} rs_volume;

/* The ground plane's deposit map (rs_march; all zero without a plane). */
typedef struct
{
  rs_float4 origin; /* xyz: a point of the plane; w > 0: the map is on */
  rs_float4 normal;
  rs_float4 u, v; /* the plane's axes */
  rs_float4 map;  /* corner along u, corner along v, texel (h), 0 */
  rs_int2 dims;   /* texels along u, v */
  rs_float scale; /* fixed-point units per unit of normalised power */
  rs_int pad_;
} rs_plane_map;

/* Arguments of the Init kernels (rsInit.cl) besides their buffers. */
typedef struct
{
  rs_volume volume; /* max_steps unused */
  rs_float4 inv_2h; /* xyz: h / (2 spacing), central differences per h */
  rs_int radius;    /* rs_smooth_axis: the Gaussian's 2 radius + 1 weights */
  rs_int axis;      /* rs_smooth_axis: 0, 1, 2 */
  rs_float eps;     /* rs_medium_points: least |n - 1| or |grad n| that refracts */
  rs_int pad_;
} rs_init_params;

/* Arguments of the lattice kernels (rsLattice.cl) besides their buffers. */
typedef struct
{
  rs_int4 dims;       /* xyz: sites, one per material point */
  rs_int4 blocks;     /* xyz: blocks of RS_B^3 sites (rs_lbl_block) */
  rs_int count;       /* sites: dims.x dims.y dims.z */
  rs_float inv_scale; /* normalised power per fixed-point unit of a stage buffer */
  rs_int num_sites;   /* monitored sites (rs_lbl_monitor) */
  rs_int pad_;
  /* The ground plane's height above site r (x, y, z, in units of h):
   * dot(plane.xyz, r) + plane.w. A site at or below the plane is vacuum for
   * the lattice; all zero without a plane. */
  rs_float4 plane;
} rs_lattice_params;

/* Arguments of rs_march besides its buffers. */
typedef struct
{
  rs_volume volume;
  rs_plane_map plane;
  rs_int path_max; /* > 0: record up to this many positions per ray */
  rs_int num_rays;
  rs_int pad_[2];
} rs_march_params;

/* Arguments of rs_transfer besides its buffers. */
typedef struct
{
  rs_int num_rays;
  rs_float scale;      /* fixed-point units per unit of normalised power times h */
  rs_int with_scatter; /* 1: accumulate the scattered power too (multiple scattering) */
  rs_int pad_;
} rs_transfer_params;

/* Camera, ground plane and environment of the view pass, in kernel units. */
typedef struct
{
  rs_float4 cam_pos;   /* xyz, w: 1 = parallel projection */
  rs_float4 cam_fwd;   /* xyz, w: tan(view angle / 2) */
  rs_float4 cam_right; /* xyz, w: parallel scale (h) */
  rs_float4 cam_up;    /* xyz, w: aspect = width / height */
  rs_float4 plane_o;   /* xyz, w: 1 = plane enabled */
  rs_float4 plane_n;   /* xyz, w: 1 = checkerboard */
  rs_float4 plane_u;   /* xyz, w: checker size (h) */
  rs_float4 plane_v;   /* xyz, w: dark-square factor */
  rs_float4 albedo;    /* xyz */
  rs_float4 plane_map; /* corner along U, corner along V, texel (h), h (world units) */
  rs_float4 env_up;    /* xyz, w: 1 = environment map */
  rs_float4 env_right;
  rs_float4 env_fwd;
} rs_view_params;

/* The image and the band of rows of one rs_view launch; rs_plane_direct_map
 * reads counts only. */
typedef struct
{
  rs_int4 image;        /* width, height, samples per pixel, seed hash */
  rs_int4 counts;       /* plane map texels along u, v (0 without a plane), lights, 0 */
  rs_int2 env_dims;     /* environment map width, height (1, 1 without one) */
  rs_int row0;          /* the band's first row */
  rs_int rows;          /* rows in the band */
  rs_int want_exit;     /* 1: write the exit directions */
  rs_int first_sample;  /* index of this launch's first sample of each pixel */
  rs_int total_samples; /* samples of the whole image (> 1: spread over the pixel) */
  rs_int pad_;
} rs_view_image;

/* A light of the view pass, in kernel units. */
typedef struct
{
  rs_float4 position;
  rs_float4 direction; /* unit */
  rs_float4 strength;  /* xyz: colour x intensity */
  rs_int type;         /* enum rs_light_type */
  rs_float cos_cone;   /* spot: cosine of the cone's half angle */
  rs_int pad_[2];
} rs_light;

/* Kernel arguments the host binds by index, apart from the others (the
 * kernels' signatures list them in this order). */
enum rs_kernel_arg
{
  RS_MARCH_ARG_HISTORY = 9,   /* rs_march: history, after the rays' state and tallies */
  RS_MARCH_ARG_PARAMS = 19,   /* rs_march: rs_march_params */
  RS_TRANSFER_ARG_ACC_SC = 3, /* rs_transfer: the scattered power's accumulator */
  RS_VIEW_ARG_IMAGE = 14      /* rs_view: rs_view_image */
};

#endif
