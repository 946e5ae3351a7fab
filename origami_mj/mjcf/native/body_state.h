// The ground robots' body state of one world from its qpos / qvel (body_state.c).
#ifndef ORIGAMI_BODY_STATE_H
#define ORIGAMI_BODY_STATE_H

#include <stdint.h>

// One robot's vertices and facets. A vertex's position is its rest position x0 plus its
// free coordinates' qpos (qadr[3 i + k] >= 0: the qpos address of coordinate k of vertex
// i, vadr[3 i + k] its qvel address; -1: held, displacement and velocity 0).
typedef struct {
  int nnode;
  const int32_t* qadr;
  const int32_t* vadr;
  const double* x0;
  const double* mass;  // kg per vertex
  double total;        // their sum
  int nface;
  const int32_t* faces;  // (nface, 3) counter-clockwise triangles
} BodyShape;

#define ORIGAMI_BODY_STATE_SIZE 10

// out[0 .. 10) = (centre of mass 3, its velocity 3, sum of the facet normals 3, the z of
// its unit vector 1): m, m/s, m^2 (twice the area vector), 1 (0 for a zero sum). qvel
// NULL: the velocity is 0. Sums run in vertex and facet order.
void origami_body_state_one(const BodyShape* b, const double* qpos, const double* qvel,
                           double* out);

#endif
