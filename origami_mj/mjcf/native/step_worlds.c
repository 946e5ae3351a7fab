// N worlds stepped in place, each in its own mjData, on MuJoCo's batch thread pool: the
// envs' native stepping (envs/_native.py). A chunk of a world is ``nstep`` calls of
// mj_step under a control row per step (written with mj_setState under ``control_spec``,
// as mujoco.rollout writes it), from a zero warm start. Nothing is copied in or out:
// the world's mjData holds its state, sensors and controls before and after.
//
// The thread pool is an mjBatch of MuJoCo's batch API (mjbatch.h), used only for its
// threads: mjb_apply runs step_one for world w on one of its threads; step_one ignores
// the batch's own mjData and steps the caller's world w. Built into the lattice plugin's
// shared library (setup.py), called through ctypes (origami_mj/mjcf/world_states.py).
//
// A world with anchors (anchor_rule.h) switches them after every sample period of
// ``sample_steps`` physics steps, here between the steps, so that a whole env step of
// several sample periods is one chunk: its health is checked after every step (qpos,
// qvel, MuJoCo's warnings) and period (the whole state: the rule never acts on a
// diverged state, and a diverged world stops stepping where it was found), and the
// solver's warm start is zeroed at the chunk's start, and at each period's start too with
// ``zero_warm_each_sample``.
//
// With a BodyShape (body_state.h) the chunk also writes each world's body state (centre of
// mass, its velocity, the facet normals' sum) before its first step and after its last,
// on its thread: the locomotion envs' reward and observation, read while the state is in
// that core's cache.

#include "anchor_rule.h"
#include "body_state.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#include <mujoco/mujoco.h>
#include <mujoco/mjbatch.h>

#define ORIGAMI_EXPORT __attribute__((visibility("default")))

typedef struct {
  const uintptr_t* models;
  const uintptr_t* datas;
  const mjtNum* control;  // world w, step s: control + w * world_stride + s * step_stride
  int64_t world_stride;
  int64_t step_stride;
  int ncontrol;
  int nstep;
  int spec;
  uint8_t* ok;
  int nout;                  // fields copied out of each world after its chunk:
  const uintptr_t* out_src;  // field f of world w starts at out_src[f * nworld + w]
  const int64_t* out_bytes;  // field f has out_bytes[f] bytes
  const uintptr_t* out_dst;  // and goes to out_dst[f] + w * out_bytes[f]
  int nworld;
  const uintptr_t* rules;  // NULL, or world w's AnchorRule* (NULL: no anchors) and
  const uintptr_t* mems;   // its anchor memory, switched every sample_steps steps
  int sample_steps;
  int zero_warm_each_sample;  // 1: the warm start is zeroed at every period's start too
  const BodyShape* body;      // NULL, or the worlds' vertices and facets: world w's body
  double* body_out;           // state before and after its chunk at body_out + w * 20
} Chunk;

// 0 when x[0 .. n) are all finite (x - x is NaN for NaN and inf, 0 otherwise)
static mjtNum bad_sum(const mjtNum* x, int n) {
  mjtNum bad = 0;
  for (int i = 0; i < n; i++) bad += x[i] - x[i];
  return bad;
}

static int bad_numbers(const mjData* d) {
  return d->warning[mjWARN_BADQPOS].number + d->warning[mjWARN_BADQVEL].number +
         d->warning[mjWARN_BADQACC].number;
}

// Chunk of world w: ok[w] = 1 when its time, qpos, qvel, act, plugin state and sensors
// are finite after the chunk, MuJoCo raised no bad-qpos/qvel/qacc warning in it (a value
// past mjMAXVAL: the builder disables the auto-reset, so the state stays visible) and its
// clock advanced by nstep timesteps (to within 1e-6 relative: where the auto-reset is on,
// it sends the world back to t = 0, and stepping stops there). The control's size is
// checked by the caller.
static mjtNum bad_state(const mjModel* m, const mjData* d) {
  return bad_sum(&d->time, 1) + bad_sum(d->qpos, m->nq) + bad_sum(d->qvel, m->nv) +
         bad_sum(d->act, m->na) + bad_sum(d->plugin_state, m->npluginstate) +
         bad_sum(d->sensordata, m->nsensordata);
}

static void step_one(const Chunk* c, int w) {
  mjModel* m = (mjModel*)c->models[w];  // the anchors move its ground sites
  mjData* d = (mjData*)c->datas[w];
  const mjtNum* u = c->control + w * c->world_stride;
  const AnchorRule* rule = c->rules ? (const AnchorRule*)c->rules[w] : NULL;
  // steps between anchor switches
  int k = rule && c->sample_steps > 0 ? c->sample_steps : c->nstep;
  mjtNum t0 = d->time;
  int warned0 = bad_numbers(d);
  int stop = 0;
  double* body = c->body ? c->body_out + (size_t)w * 2 * ORIGAMI_BODY_STATE_SIZE : NULL;
  if (body) origami_body_state_one(c->body, d->qpos, d->qvel, body);
  mju_zero(d->qacc_warmstart, m->nv);
  for (int s = 0; s < c->nstep && !stop; s++) {
    if (rule && s > 0 && s % k == 0 && c->zero_warm_each_sample) {
      mju_zero(d->qacc_warmstart, m->nv);
    }
    mj_setState(m, d, u + s * c->step_stride, (unsigned int)c->spec);
    mjtNum before = d->time;
    mj_step(m, d);
    stop = !(d->time > before);  // auto-reset (or a clock that stopped)
    if (rule && !stop) {
      // a world with anchors (steps of ~100 us) is checked after every step, its whole
      // state after every period, before the rule reads it
      if ((s + 1) % k == 0) {
        stop = bad_state(m, d) != 0 || bad_numbers(d) != warned0;
        if (!stop) origami_anchor_switch(rule, m, d, (double*)c->mems[w], NULL, NULL, NULL);
      } else {
        stop = bad_sum(d->qpos, m->nq) + bad_sum(d->qvel, m->nv) != 0 ||
               bad_numbers(d) != warned0;
      }
    }
  }
  mjtNum bad = bad_state(m, d);
  mjtNum t1 = t0 + c->nstep * m->opt.timestep;
  if (body) origami_body_state_one(c->body, d->qpos, d->qvel, body + ORIGAMI_BODY_STATE_SIZE);
  c->ok[w] = !stop && bad == 0 && bad_numbers(d) == warned0 &&
             fabs(d->time - t1) < 1e-6 * mju_max(1, t1);
  // the fields the env reads next, copied while this thread has them in its cache
  for (int f = 0; f < c->nout; f++) {
    memcpy((char*)c->out_dst[f] + w * c->out_bytes[f],
           (const void*)c->out_src[(int64_t)f * c->nworld + w], c->out_bytes[f]);
  }
}

static void step_task(const mjModel* m_batch, mjData* d_batch, int w, void* arg) {
  step_one((const Chunk*)arg, w);
}

// A pool of nthread threads (the caller's included) for up to nworld worlds of model m;
// NULL with the reason in error on failure.
ORIGAMI_EXPORT mjBatch* origami_pool_make(const mjModel* m, int nworld, int nthread,
                                          char* error, int error_sz) {
  mjBatchConfig config;
  mjb_defaultConfig(&config);
  config.nthread = nthread;
  config.persistent = 0;  // one (unused) mjData per thread
  return mjb_makeBatch(m, nworld, &config, error, error_sz);
}

ORIGAMI_EXPORT void origami_pool_delete(mjBatch* pool) { mjb_deleteBatch(pool); }

// Steps worlds 0 .. n-1 (models[w], datas[w]) by one chunk each (strides in numbers;
// 0 repeats a row) on pool's threads (NULL: on the calling thread, in order), switching
// their anchors every sample_steps steps where rules is not NULL (rules, mems,
// zero_warm_each_sample as in Chunk), and copies nout fields of each out after its chunk
// (out_*, as in Chunk), and their body states where body is not NULL (body, body_out as
// in Chunk); ok[w] as step_one says. Returns the number of ok worlds, -1 - w when world w's control size under control_spec is not ncontrol, or
// -1 - n - k when the pool reported k worlds failed with a MuJoCo error (their ok is 0).
ORIGAMI_EXPORT int origami_step_worlds(mjBatch* pool, int n, const uintptr_t* models,
                                       const uintptr_t* datas, const mjtNum* control,
                                       int64_t world_stride, int64_t step_stride,
                                       int ncontrol, int nstep,
                                       int control_spec, uint8_t* ok, int nout,
                                       const uintptr_t* out_src, const int64_t* out_bytes,
                                       const uintptr_t* out_dst, const uintptr_t* rules,
                                       const uintptr_t* mems, int sample_steps,
                                       int zero_warm_each_sample, const BodyShape* body,
                                       double* body_out) {
  for (int w = 0; w < n; w++) {
    if (mj_stateSize((const mjModel*)models[w], (unsigned int)control_spec) != ncontrol) {
      return -1 - w;
    }
  }
  Chunk c = {models, datas, control, world_stride, step_stride, ncontrol, nstep,
             control_spec, ok, nout, out_src, out_bytes, out_dst, n, rules, mems,
             sample_steps, zero_warm_each_sample, body, body_out};
  if (!pool) {
    for (int w = 0; w < n; w++) step_one(&c, w);
  } else {
    // worlds 0 .. n-1 are the pool's first n simulations
    int ids_stack[256];
    int* ids = n <= 256 ? ids_stack : (int*)mju_malloc(sizeof(int) * n);
    for (int w = 0; w < n; w++) ids[w] = w;
    memset(ok, 0, n);
    int nfail = mjb_apply(pool, ids, n, step_task, &c, 0);
    if (ids != ids_stack) mju_free(ids);
    if (nfail) return -1 - n - nfail;
  }
  int nok = 0;
  for (int w = 0; w < n; w++) nok += ok[w];
  return nok;
}
