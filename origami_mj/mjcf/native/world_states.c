// Batched state copies between N worlds' mjData and contiguous arrays, for the native
// stepping of the envs (envs/_native.py): a chunk of N worlds costs one call each way
// instead of N Python calls of mj_getState / mj_setState (about 7 us per world per chunk,
// a fifth of the reservoir env's Python time at N = 64).
//
// Worlds are given as arrays of mjModel* and mjData* addresses (the bindings'
// ``_address``); every world's state has ``nstate`` numbers under ``spec``, checked.
// Built into the same shared library as the lattice plugin (setup.py) and called
// through ctypes (origami_mj/mjcf/world_states.py).

#include <math.h>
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

// The end of a rollout chunk of n worlds. World w's final state is
// states[w * state_stride ...] (nstate numbers under spec, time first) and its last sensor
// readings sens[w * sens_stride ...] (nsens numbers); it started at time t0[w * t0_stride].
// ok[w] = 1 when every one of those numbers is finite and the clock advanced by
// ``advance`` to within ``tol`` (MuJoCo's auto-reset after a numerical warning sends it
// back to t = 0), else 0. For each ok world: its state, sensordata and (ctrl not NULL)
// ctrl from ctrl[w * ctrl_stride ...] (nctrl = nu numbers) are written into its mjData.
// Strides in numbers: rows of strided views (the last step of rollout's (N, nstep, k)
// outputs) are read in place. Returns the number of ok worlds, or -1 - w when world w's
// sizes do not match (nothing written for it or after it).
ORIGAMI_EXPORT int origami_end_chunk(int n, const uintptr_t* models, const uintptr_t* datas,
                                     const mjtNum* t0, int64_t t0_stride, double advance,
                                     double tol, const mjtNum* states, int nstate,
                                     int64_t state_stride, int spec, const mjtNum* sens,
                                     int nsens, int64_t sens_stride, const mjtNum* ctrl,
                                     int nctrl, int64_t ctrl_stride, uint8_t* ok) {
  int nok = 0;
  for (int w = 0; w < n; w++) {
    const mjModel* m = (const mjModel*)models[w];
    mjData* d = (mjData*)datas[w];
    if (mj_stateSize(m, (unsigned int)spec) != nstate || m->nsensordata != nsens ||
        (ctrl && m->nu != nctrl)) {
      return -1 - w;
    }
    const mjtNum* x = states + w * state_stride;
    const mjtNum* y = sens + w * sens_stride;
    // NaN and inf make the sum of x - x non-zero (NaN), finite values make it 0
    mjtNum bad = 0;
    for (int i = 0; i < nstate; i++) bad += x[i] - x[i];
    for (int i = 0; i < nsens; i++) bad += y[i] - y[i];
    ok[w] = bad == 0 && fabs(x[0] - (t0[w * t0_stride] + advance)) < tol;
    if (!ok[w]) continue;
    nok++;
    mj_setState(m, d, x, (unsigned int)spec);
    memcpy(d->sensordata, y, sizeof(mjtNum) * nsens);
    if (ctrl) memcpy(d->ctrl, ctrl + w * ctrl_stride, sizeof(mjtNum) * m->nu);
  }
  return nok;
}

// out[i * nbytes ...] = the nbytes at ptrs[i], i < n: one field (qpos, sensordata, ...)
// of N worlds gathered into one array; the field's addresses are cached per world list
// by the caller (each mjData's arrays stay where they are for its lifetime).
ORIGAMI_EXPORT void origami_gather(int n, const uintptr_t* ptrs, int64_t nbytes, char* out) {
  for (int i = 0; i < n; i++) memcpy(out + (size_t)i * nbytes, (const void*)ptrs[i], nbytes);
}
