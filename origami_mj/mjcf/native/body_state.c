// The ground robots' body state from a world's qpos / qvel: the centre of mass of the
// vertices, its velocity, the sum of the facet normals and the z of its unit vector (the
// envs' reward, observation and fall rule, envs/_ground_robot.py). In numpy these are a
// dozen small array operations per step. The C stepping (step_worlds.c) computes them
// before and after each world's chunk on the thread that steps it; origami_body_state
// computes them for N rows of qpos / qvel, through ctypes
// (origami_mj/simulation/body_state.py).

#include "body_state.h"

#include <math.h>
#include <stddef.h>

#define ORIGAMI_EXPORT __attribute__((visibility("default")))

// vertex i's position: its rest position plus its free coordinates' qpos
static void position(const BodyShape* b, const double* qpos, int i, double* x) {
  for (int k = 0; k < 3; k++) {
    int a = b->qadr[3 * i + k];
    x[k] = b->x0[3 * i + k] + (a >= 0 ? qpos[a] : 0.0);
  }
}

void origami_body_state_one(const BodyShape* b, const double* qpos, const double* qvel,
                            double* out) {
  double c[3] = {0, 0, 0}, cv[3] = {0, 0, 0};
  for (int i = 0; i < b->nnode; i++) {
    double x[3];
    position(b, qpos, i, x);
    for (int k = 0; k < 3; k++) {
      c[k] += b->mass[i] * x[k];
      int a = b->vadr[3 * i + k];
      if (qvel && a >= 0) cv[k] += b->mass[i] * qvel[a];
    }
  }
  double s[3] = {0, 0, 0};
  for (int f = 0; f < b->nface; f++) {
    double p[3], q[3], r[3];
    position(b, qpos, b->faces[3 * f], p);
    position(b, qpos, b->faces[3 * f + 1], q);
    position(b, qpos, b->faces[3 * f + 2], r);
    double u0 = q[0] - p[0], u1 = q[1] - p[1], u2 = q[2] - p[2];
    double t0 = r[0] - p[0], t1 = r[1] - p[1], t2 = r[2] - p[2];
    s[0] += u1 * t2 - u2 * t1;
    s[1] += u2 * t0 - u0 * t2;
    s[2] += u0 * t1 - u1 * t0;
  }
  double norm = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  for (int k = 0; k < 3; k++) {
    out[k] = c[k] / b->total;
    out[3 + k] = cv[k] / b->total;
    out[6 + k] = s[k];
  }
  out[9] = norm > 0 ? s[2] / norm : 0.0;
}

// Rows w < n: out[w * 10 ...] = origami_body_state_one of qpos + w * qpos_stride (qvel
// likewise; NULL: no velocity).
ORIGAMI_EXPORT void origami_body_state(const BodyShape* b, int n, const double* qpos,
                                      int64_t qpos_stride, const double* qvel,
                                      int64_t qvel_stride, double* out) {
  for (int w = 0; w < n; w++) {
    const double* v = qvel ? qvel + (size_t)w * qvel_stride : NULL;
    origami_body_state_one(b, qpos + (size_t)w * qpos_stride, v,
                           out + (size_t)w * ORIGAMI_BODY_STATE_SIZE);
  }
}
