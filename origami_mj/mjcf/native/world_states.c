// Batched copies between N worlds' mjData and contiguous arrays, for the envs' batched
// hooks (envs/_batch.py), the robots' anchor switching and the benchmarks' recording of
// chunks (envs/_native.py): one call for N worlds instead of N Python calls of
// mj_getState or N numpy copies.
//
// Worlds are given as arrays of mjModel* and mjData* addresses (the bindings'
// ``_address``); every world's state has ``nstate`` numbers under ``spec``, checked.
// Built into the same shared library as the lattice plugin (setup.py) and called
// through ctypes (origami_mj/mjcf/world_states.py).

#include <stdint.h>
#include <string.h>

#include <mujoco/mujoco.h>

#define ORIGAMI_EXPORT __attribute__((visibility("default")))

// out[i * nstate ...] = world i's state under spec, i < n. Returns 0, or -1 - i when
// world i's state size is not nstate (nothing written for it or after it).
ORIGAMI_EXPORT int origami_get_states(int n, const uintptr_t* models, const uintptr_t* datas,
                                      mjtNum* out, int nstate, int spec) {
  for (int i = 0; i < n; i++) {
    const mjModel* m = (const mjModel*)models[i];
    if (mj_stateSize(m, (unsigned int)spec) != nstate) return -1 - i;
    mj_getState(m, (const mjData*)datas[i], out + (size_t)i * nstate, (unsigned int)spec);
  }
  return 0;
}

// out[i * nbytes ...] = the nbytes at ptrs[i], i < n: one field (qpos, sensordata, ...)
// of N worlds gathered into one array; the field's addresses are cached per world list
// by the caller (each mjData's arrays stay where they are for its lifetime).
ORIGAMI_EXPORT void origami_gather(int n, const uintptr_t* ptrs, int64_t nbytes, char* out) {
  for (int i = 0; i < n; i++) memcpy(out + (size_t)i * nbytes, (const void*)ptrs[i], nbytes);
}

// The nbytes at ptrs[i] = in[i * nbytes ...], i < n: origami_gather's inverse (one field
// of N worlds written from one array, e.g. the anchors' eq_active).
ORIGAMI_EXPORT void origami_scatter(int n, const uintptr_t* ptrs, int64_t nbytes,
                                    const char* in) {
  for (int i = 0; i < n; i++) memcpy((void*)ptrs[i], in + (size_t)i * nbytes, nbytes);
}
