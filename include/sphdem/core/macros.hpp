#pragma once
/// \file
/// \brief The one host/device qualifier macro of sphdem.
///
/// Physics headers mark every function that must run in device code with
/// SPHDEM_HOST_DEVICE; with a host compiler it expands to nothing, so the same
/// source compiles with g++ and nvcc.

#if defined(__CUDACC__)
#define SPHDEM_HOST_DEVICE __host__ __device__
#define SPHDEM_DEVICE_COMPILE 1
#else
#define SPHDEM_HOST_DEVICE
#endif

#define SPHDEM_INLINE SPHDEM_HOST_DEVICE inline

/// For the small per-particle tensor functions of the stress update: g++ leaves them out of line
/// in the large fused sweeps (perf: 5 % of the 2D soil step in calls), so they are forced in.
#if defined(__CUDACC__)
#define SPHDEM_FORCE_INLINE __forceinline__ __host__ __device__
#elif defined(__GNUC__)
#define SPHDEM_FORCE_INLINE inline __attribute__((always_inline))
#else
#define SPHDEM_FORCE_INLINE inline
#endif

/// A lambda that may run on the device: capture by value, host and device.
#define SPHDEM_LAMBDA [=] SPHDEM_HOST_DEVICE
