/*
 * The memory-bandwidth probe: the STREAM triad a = b + s c on float4
 * elements. Byte model: 2 reads and 1 write of 16 bytes per element (48 B);
 * the write-allocate read that a CPU's cache adds for `a` is not counted,
 * as in STREAM.
 */
__kernel void rs_triad(__global float4* a, __global const float4* b, __global const float4* c,
  const float s, const ulong count)
{
  const size_t i = get_global_id(0);
  if (i < count)
  {
    a[i] = b[i] + s * c[i];
  }
}
