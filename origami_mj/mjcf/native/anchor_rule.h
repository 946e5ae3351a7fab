// The ground robots' anchor rule (origami_mj/robots/anchors.py): after each sample period
// an anchor vertex grips the ground (its connect equality switched on, the world end moved
// to where the vertex is) when its crease's excess fold passes grip_at with the vertex on
// the ground, and lets go when it drops below release_at. One implementation, in C: the
// robots' Python sample loop calls it through ctypes, the envs' C stepping (step_worlds.c)
// between the sample periods of an env step.

#ifndef ORIGAMI_ANCHOR_RULE_H
#define ORIGAMI_ANCHOR_RULE_H

#include <stdint.h>

#include <mujoco/mujoco.h>

// One robot design's anchors (read only; the arrays are owned by the Python side).
typedef struct {
  int32_t nanchor;
  int32_t is_signed;     // 1: the signed mean of phi (AnchorSet.signs); 0: mean |phi - pi|
  int32_t on_rate;       // 1: the switching signal is the rate of the (led) excess fold
  int32_t nsensor;       // sensors the excess reads (the first of sensordata)
  const int32_t* first;  // (nanchor + 1): anchor i sums entries first[i] .. first[i+1]-1
  const int32_t* col;    // the sensor column of each entry
  const double* weight;  // its weight (+-1 / the anchor's crease count)
  const double* rest;    // (nanchor) the sum at the rest state
  const int32_t* eq;     // (nanchor) the anchor's equality id
  const int32_t* site;   // (nanchor) its ground site id
  const int32_t* qadr;   // (nanchor * 3) qpos address of the vertex's x, y, z (-1: fixed)
  const double* x0;      // (nanchor * 3) the vertex's reference position, m
  double grip_at, release_at, max_gap;  // rad (rad/s with on_rate), rad, m
  double ground_height, node_radius;    // m
  double sample_period;                 // s
} AnchorRule;

// A world's anchor memory: ORIGAMI_ANCHOR_MEMORY(nanchor) doubles, written by the rule
// (the previous sample) and by Python (the lead filter's parameters, set with the turn).
enum {
  ANCHOR_HAS_PREV = 0,  // 1 once a sample has been switched since the reset
  ANCHOR_LEAD_ON,       // 1: the lead filter acts on the anchors with LEAD_MASK set
  ANCHOR_LEAD_COS,      // cos(a), a the lead (rad of the gait's cycle)
  ANCHOR_LEAD_SIN,      // sin(a)
  ANCHOR_LEAD_OMEGA,    // the gait's angular frequency, rad/s
  ANCHOR_HEADER         // then: lead mask, previous excess, previous signal (nanchor each)
};
#define ORIGAMI_ANCHOR_MEMORY(na) (ANCHOR_HEADER + 3 * (na))

// Switch world (m, d)'s anchors after a sample period from the sensors phi (NULL: the
// first nsensor of d->sensordata) and the anchor vertices' positions xa ((nanchor, 3),
// NULL: from d->qpos); writes d->eq_active, m->site_pos of the new grips, memory, and
// now[i] (may be NULL) = anchor i grips.
void origami_anchor_switch(const AnchorRule* r, mjModel* m, mjData* d, double* memory,
                           const double* phi, const double* xa, uint8_t* now);

#endif
