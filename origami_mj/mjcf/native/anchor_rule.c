// The ground robots' anchor rule (anchor_rule.h): the excess fold of each anchor's creases,
// the switching signal (a lead filter while a robot turns, a rate for anchors that switch
// on the fold rate), and the grip / release with hysteresis. Called by the robots' sample
// loop through ctypes (origami_mj/robots/anchors.py) and by the envs' C stepping
// between sample periods (step_worlds.c): the same arithmetic for both.

#include "anchor_rule.h"

#include <math.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846  // math.pi
#endif

#define ORIGAMI_EXPORT __attribute__((visibility("default")))

// e[i] = the anchor's (signed) mean excess fold over its rest value, rad. The sum's order
// is numpy's add.reduceat over a short segment (the first entry plus the sum of the
// others, left to right), the Python rule this replaced.
static void excess_folds(const AnchorRule* r, const double* phi, double* e) {
  for (int i = 0; i < r->nanchor; i++) {
    double first = 0, rest = 0;
    for (int k = r->first[i]; k < r->first[i + 1]; k++) {
      double v = phi[r->col[k]];
      if (!r->is_signed) v = fabs(v - M_PI);
      v *= r->weight[k];
      if (k == r->first[i]) {
        first = v;
      } else if (k == r->first[i] + 1) {
        rest = v;
      } else {
        rest += v;
      }
    }
    double sum = r->first[i + 1] - r->first[i] > 1 ? first + rest : first;
    e[i] = sum - r->rest[i];
  }
}

// e (in: excess folds, out: switching signals), and the memory of this sample.
static void switch_signals(const AnchorRule* r, double* mem, double* e) {
  int na = r->nanchor;
  int has_prev = mem[ANCHOR_HAS_PREV] != 0;
  const double* mask = mem + ANCHOR_HEADER;
  double* prev_excess = mem + ANCHOR_HEADER + na;
  double* prev_signal = mem + ANCHOR_HEADER + 2 * na;
  int lead = mem[ANCHOR_LEAD_ON] != 0;
  double ca = mem[ANCHOR_LEAD_COS], sa = mem[ANCHOR_LEAD_SIN];
  double omega = mem[ANCHOR_LEAD_OMEGA];
  for (int i = 0; i < na; i++) {
    double x = e[i];
    if (lead && mask[i] != 0) {
      // cos(a) e + sin(a) (de/dt) / omega: e advanced by a for a harmonic fold
      double rate = has_prev ? (x - prev_excess[i]) / r->sample_period : 0.0;
      x = ca * e[i] + sa * rate / omega;
    }
    prev_excess[i] = e[i];
    if (r->on_rate) {
      double rate = has_prev ? (x - prev_signal[i]) / r->sample_period : 0.0;
      prev_signal[i] = x;
      x = rate;
    }
    e[i] = x;
  }
  mem[ANCHOR_HAS_PREV] = 1;
}

void origami_anchor_switch(const AnchorRule* r, mjModel* m, mjData* d, double* mem,
                           const double* phi, const double* xa, uint8_t* now) {
  int na = r->nanchor;
  if (na == 0) return;
  double s[na];
  excess_folds(r, phi ? phi : d->sensordata, s);
  switch_signals(r, mem, s);
  for (int i = 0; i < na; i++) {
    double x[3];
    for (int k = 0; k < 3; k++) {
      if (xa) {
        x[k] = xa[3 * i + k];
      } else {
        int adr = r->qadr[3 * i + k];
        x[k] = adr >= 0 ? r->x0[3 * i + k] + d->qpos[adr] : r->x0[3 * i + k];
      }
    }
    double gap = x[2] - r->ground_height - r->node_radius;
    int was = d->eq_active[r->eq[i]] != 0;
    int grip = was ? s[i] > r->release_at : (s[i] > r->grip_at && gap <= r->max_gap);
    if (grip && !was) {
      // the world end goes where the vertex is: it grips without a jerk
      memcpy(m->site_pos + 3 * r->site[i], x, sizeof(x));
    }
    d->eq_active[r->eq[i]] = (mjtByte)grip;
    if (now) now[i] = (uint8_t)grip;
  }
}

// out[w * na ...] = the excess folds of n rows of sensors (phi, rows phi_stride apart).
ORIGAMI_EXPORT void origami_anchor_excess(const AnchorRule* r, int n, const double* phi,
                                          int64_t phi_stride, double* out) {
  for (int w = 0; w < n; w++) excess_folds(r, phi + w * phi_stride, out + w * r->nanchor);
}

// e (n, na) excess folds -> switching signals, world w with memory mems[w] (written).
ORIGAMI_EXPORT void origami_anchor_signals(const AnchorRule* r, int n, const uintptr_t* mems,
                                           double* e) {
  for (int w = 0; w < n; w++) switch_signals(r, (double*)mems[w], e + w * r->nanchor);
}

// Switch the anchors of n worlds (rules[w], models[w], datas[w], mems[w]) after a sample
// period, from their sensors phi (rows phi_stride apart; NULL: their sensordata) and the
// anchor vertices' positions x ((na, 3) rows x_stride apart; NULL: from their qpos);
// now (n, na): the anchors that grip.
ORIGAMI_EXPORT void origami_switch_anchors(int n, const uintptr_t* rules,
                                           const uintptr_t* models, const uintptr_t* datas,
                                           const uintptr_t* mems, const double* phi,
                                           int64_t phi_stride, const double* x,
                                           int64_t x_stride, uint8_t* now) {
  for (int w = 0; w < n; w++) {
    const AnchorRule* r = (const AnchorRule*)rules[w];
    origami_anchor_switch(r, (mjModel*)models[w], (mjData*)datas[w], (double*)mems[w],
                          phi ? phi + w * phi_stride : NULL, x ? x + w * x_stride : NULL,
                          now + (int64_t)w * r->nanchor);
  }
}
