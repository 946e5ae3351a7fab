// origami.lattice: bar-and-hinge origami forces as a MuJoCo engine plugin.
//
// Capabilities: PASSIVE (bar, hinge and damping forces added to qfrc_passive at every
// evaluation, so every stage of RK4 sees them) and SENSOR (unwrapped crease angles).
//
// Model (SI units), Eqs. 5.3-5.14 of Bhovad (2021):
//   bar (p, q, L0, EA):  f = EA (l - L0) / l_s along the bar, l_s = l ('current', Eq. 5.3)
//                        or L0 ('rest', Hookean).
//   hinge (i, j, k, l):  axis j->k, wing i on the left and l on the right seen from the
//                        top side. phi = pi + atan2((n1 x n2).e/|e|, n1.n2),
//                        n1 = e x (x_i - x_j), n2 = (x_l - x_j) x e. Valley < pi < mountain.
//                        Moment -K (phi - phi_rest), K = kb * L0 ('rest') or kb * l
//                        ('current', the appendix code). Actuated hinges (channel >= 0):
//                        phi_rest = phi0 + W tanh(ctrl[channel])  (Eqs. 5.12-5.14).
//   damping (Appendix C.1 form of Eqs. 5.10-5.11): per bar c/2 (v_q - v_p) on p and the
//                        opposite on q, c = 2 zeta sqrt(EA/l_s * (m_p + m_q)/2)
//                        (damping_law 'mean', reciprocal); or C.1's myode exactly
//                        (damping_law 'node'): node i gets zeta sqrt(EA/l_s * m_i) (v_j - v_i),
//                        its own mass, so with unequal masses the pair is not equal and
//                        opposite (momentum is not conserved). Equal masses: identical.
//
// Nodes are the bodies node_body0 .. node_body0 + nnode - 1, children of the world with
// identity orientation, each with 0..3 world-aligned slide joints (a missing joint is a
// fixed axis). Positions are read from qpos directly (body_pos + qpos * axis), so the
// forces do not depend on the kinematics stage having run.
//
// Plugin state: three mjtNum per hinge, the continuous (unwrapped) angle of the latest
// evaluation and a 2-vector pointing at (angle - pi); each evaluation takes the
// representative of phi mod 2 pi nearest to it and stores it back, so creases driven
// through 0 / 2 pi keep a continuous angle. (Updating it at evaluation time rather than
// in an advance callback saves recomputing every angle once per step; the reference
// only has to be within pi of the truth.)
//
// Divergence watch (the NHEALTH mjtNum after the hinge fields, see HEALTH_*): every force
// evaluation (so every step, and every RK4 stage) measures the largest bar strain
// |l/L0 - 1|, the largest crease excursion |phi - phi_rest| from the current rest angle and
// whether the node positions and velocities are finite. The first evaluation past a bound
// (custom numerics origami_max_strain / origami_max_excursion of the model, read at every
// evaluation so they can be changed at run time; a missing one means no bound) latches the
// status, the time and the worst bar and crease of that evaluation; later evaluations leave
// them alone until a reset or a set state. Running maxima since the reset are kept too.
// Because the record lives in plugin_state it is part of every state mujoco.rollout
// returns, per row of a batch, so no caller can sample past a blow-up.

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <mujoco/mujoco.h>

#define TWO_PI 6.283185307179586476925286766559
#define PI_ 3.14159265358979323846264338327950
#define NHINGE_FIELDS 9
#define NBAR_FIELDS 4

// Building with -DORIGAMI_NO_WATCH removes the divergence watch (its state fields stay,
// zero) and -DORIGAMI_LATTICE_NAME='"..."' renames the plugin: benchmarks/watch_cost.py
// compiles that twin to measure what the watch costs.
#ifndef ORIGAMI_LATTICE_NAME
#define ORIGAMI_LATTICE_NAME "origami.lattice"
#endif
#ifdef ORIGAMI_NO_WATCH
#define WATCHED(...)
#else
#define WATCHED(...) __VA_ARGS__
#endif

// the divergence record, after the 3 * nhinge angle fields of the plugin state
enum {
  HEALTH_STATUS,      // 0 healthy, 1 bar strain, 2 crease excursion, 3 non-finite state
  HEALTH_TIME,        // s, simulated time of the evaluation that tripped
  HEALTH_BAR,         // worst bar of that evaluation
  HEALTH_STRAIN,      // its strain l/L0 - 1
  HEALTH_HINGE,       // worst crease of that evaluation (largest excursion)
  HEALTH_EXCURSION,   // its phi - phi_rest, rad
  HEALTH_MAX_STRAIN,  // largest |strain| of any evaluation since the reset
  HEALTH_MAX_EXCURSION,  // largest |phi - phi_rest| since the reset, rad
  NHEALTH
};

typedef struct {
  const mjModel* model;  // the model these parameters were read from
  char* attr;  // a copy of that model's config attribute block of this instance
  int nattr;   // its length, chars (-1: unknown, never matched)
  int body0;   // the first node body
  int model_nu;  // that model's nu (the size of tanh_u)
  int nnode, nbar, nhinge, nsensor;
  int* qadr;  // 3 * nnode, -1 for a fixed axis
  int* vadr;  // 3 * nnode
  mjtNum* ref;   // 3 * nnode body positions
  mjtNum* mass;  // nnode
  int* bar_p;
  int* bar_q;
  mjtNum* bar_l0;
  mjtNum* bar_ea;
  mjtNum* bar_inv_l0;  // 1 / L0, for the strain bound
  int* hnode;       // 4 * nhinge
  mjtNum* h_kb;     // stiffness per unit length, N/rad
  mjtNum* h_l0;     // axis rest length, m
  mjtNum* h_K;      // k_b * L0, N m/rad
  mjtNum* h_phi0;   // rest angle, rad
  int* h_ch;        // actuator id or -1
  mjtNum* h_w;      // actuation weight, rad
  int* sensor_hinge;
  mjtNum zeta;
  int bar_current;
  int hinge_current;
  int hinge_forces;  // 0: hinges only sensed, no forces (benchmark ablation)
  int damping_node;  // 1: C.1's per-node-mass damping (not reciprocal), 0: mean mass
  int strain_adr, excursion_adr;  // model numeric_data addresses of the bounds, -1: none
  mjtNum* x;  // scratch 3 * nnode
  mjtNum* v;
  mjtNum* f;
  mjtNum* tanh_u;  // 1 + nu: 0, then tanh of each control input, once per evaluation
  // the mjData this belongs to: a pointer copied into another mjData without the plugin's
  // copy callback (the Python bindings' unpickling copies plugin_data as a raw number) is
  // not that data's, which then gets its own at its first evaluation and never frees
  // this one (it would free it twice: once for each data)
  const mjData* owner;
} Lattice;

static const char* kAttributes[] = {"nnode", "node_body0", "bars", "hinges", "zeta",
                                    "bar_law", "hinge_law", "sensors", "hinge_forces",
                                    "damping_law"};

static int count_numbers(const char* s) {
  int n = 0;
  char* end;
  const char* p = s;
  while (1) {
    strtod(p, &end);
    if (end == p) break;
    n++;
    p = end;
  }
  return n;
}

// parse up to max numbers from s into out; returns count
static int parse_numbers(const char* s, mjtNum* out, int max) {
  int n = 0;
  char* end;
  const char* p = s;
  while (n < max) {
    double val = strtod(p, &end);
    if (end == p) break;
    out[n++] = val;
    p = end;
  }
  return n;
}

static const char* config(const mjModel* m, int instance, const char* key) {
  const char* s = mj_getPluginConfig(m, instance, key);
  return s ? s : "";
}

// address in numeric_data of the one-number custom numeric `name`, or -1
static int numeric_adr(const mjModel* m, const char* name) {
  int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  return (id >= 0 && m->numeric_size[id] >= 1) ? m->numeric_adr[id] : -1;
}

static void lattice_free(Lattice* L) {
  if (!L) return;
  free(L->qadr); free(L->vadr); free(L->ref); free(L->mass);
  free(L->bar_p); free(L->bar_q); free(L->bar_l0); free(L->bar_ea); free(L->bar_inv_l0);
  free(L->hnode); free(L->h_kb); free(L->h_l0); free(L->h_K); free(L->h_phi0); free(L->h_ch);
  free(L->h_w); free(L->sensor_hinge); free(L->x); free(L->v); free(L->f); free(L->tanh_u);
  free(L->attr);
  free(L);
}

// the config attribute block of `instance` in m->plugin_attr: its start and length
// (-1 when the instances' blocks are not in order)
static int attr_block(const mjModel* m, int instance, const char** start) {
  int a = m->plugin_attradr[instance];
  int b = instance + 1 < m->nplugin ? m->plugin_attradr[instance + 1] : m->npluginattr;
  *start = m->plugin_attr + a;
  return b >= a ? b - a : -1;
}

// the node bodies' joint addresses, reference positions and masses from m (the parts of
// the parameters that are not in the config strings); 0 on success
static int bind_nodes(Lattice* L, const mjModel* m) {
  int n = L->nnode, body0 = L->body0;
  if (n <= 0 || body0 <= 0 || body0 + n > m->nbody) {
    mju_warning("origami.lattice: bad nnode/node_body0 (%d, %d, nbody %d)", n, body0,
                (int)m->nbody);
    return -1;
  }
  for (int a = 0; a < n; a++) {
    int b = body0 + a;
    if (m->body_parentid[b] != 0) {
      mju_warning("origami.lattice: node body %d is not a child of the world", b);
      return -1;
    }
    for (int c = 0; c < 3; c++) {
      L->qadr[3 * a + c] = -1;
      L->vadr[3 * a + c] = -1;
      L->ref[3 * a + c] = m->body_pos[3 * b + c];
    }
    L->mass[a] = m->body_mass[b];
    for (int jj = 0; jj < m->body_jntnum[b]; jj++) {
      int jnt = m->body_jntadr[b] + jj;
      const mjtNum* ax = m->jnt_axis + 3 * jnt;
      int c = -1;
      for (int t = 0; t < 3; t++) {
        if (fabs(ax[t] - 1.0) < 1e-12 && fabs(ax[(t + 1) % 3]) < 1e-12 &&
            fabs(ax[(t + 2) % 3]) < 1e-12) c = t;
      }
      if (m->jnt_type[jnt] != mjJNT_SLIDE || c < 0 || L->qadr[3 * a + c] >= 0) {
        mju_warning("origami.lattice: node body %d needs distinct +x/+y/+z slide joints", b);
        return -1;
      }
      L->qadr[3 * a + c] = m->jnt_qposadr[jnt];
      L->vadr[3 * a + c] = m->jnt_dofadr[jnt];
    }
  }
  L->strain_adr = numeric_adr(m, "origami_max_strain");
  L->excursion_adr = numeric_adr(m, "origami_max_excursion");
  return 0;
}

static Lattice* lattice_new(const mjModel* m, int instance) {
  Lattice* L = (Lattice*)calloc(1, sizeof(Lattice));
  if (!L) return NULL;
  L->model = m;
  L->nnode = atoi(config(m, instance, "nnode"));
  L->body0 = atoi(config(m, instance, "node_body0"));
  const char* block;
  L->nattr = attr_block(m, instance, &block);
  if (L->nattr >= 0) {
    L->attr = (char*)malloc(L->nattr + 1);
    memcpy(L->attr, block, L->nattr);
  }
  const char* sbars = config(m, instance, "bars");
  const char* shinges = config(m, instance, "hinges");
  const char* ssens = config(m, instance, "sensors");
  int nbarnum = count_numbers(sbars), nhnum = count_numbers(shinges);
  if (nbarnum % NBAR_FIELDS || nhnum % NHINGE_FIELDS) {
    mju_warning("origami.lattice: bars need %d numbers each, hinges %d", NBAR_FIELDS,
                NHINGE_FIELDS);
    lattice_free(L);
    return NULL;
  }
  L->nbar = nbarnum / NBAR_FIELDS;
  L->nhinge = nhnum / NHINGE_FIELDS;
  L->nsensor = count_numbers(ssens);
  int n = L->nnode > 0 ? L->nnode : 0;
  L->qadr = (int*)malloc(sizeof(int) * 3 * n + 1);
  L->vadr = (int*)malloc(sizeof(int) * 3 * n + 1);
  L->ref = (mjtNum*)malloc(sizeof(mjtNum) * 3 * n + 1);
  L->mass = (mjtNum*)malloc(sizeof(mjtNum) * n + 1);
  L->x = (mjtNum*)malloc(sizeof(mjtNum) * 3 * n + 1);
  L->v = (mjtNum*)malloc(sizeof(mjtNum) * 3 * n + 1);
  L->f = (mjtNum*)malloc(sizeof(mjtNum) * 3 * n + 1);
  if (bind_nodes(L, m)) {
    lattice_free(L);
    return NULL;
  }
  int nb = L->nbar, nh = L->nhinge;
  mjtNum* buf = (mjtNum*)malloc(sizeof(mjtNum) * (nbarnum > nhnum ? nbarnum : nhnum) + 8);
  L->bar_p = (int*)malloc(sizeof(int) * nb + 1);
  L->bar_q = (int*)malloc(sizeof(int) * nb + 1);
  L->bar_l0 = (mjtNum*)malloc(sizeof(mjtNum) * nb + 1);
  L->bar_ea = (mjtNum*)malloc(sizeof(mjtNum) * nb + 1);
  L->bar_inv_l0 = (mjtNum*)malloc(sizeof(mjtNum) * nb + 1);
  parse_numbers(sbars, buf, nbarnum);
  for (int e = 0; e < nb; e++) {
    const mjtNum* r = buf + NBAR_FIELDS * e;
    L->bar_p[e] = (int)r[0];
    L->bar_q[e] = (int)r[1];
    L->bar_l0[e] = r[2];
    L->bar_ea[e] = r[3];
    L->bar_inv_l0[e] = 1.0 / r[2];
    if (L->bar_p[e] < 0 || L->bar_p[e] >= n || L->bar_q[e] < 0 || L->bar_q[e] >= n ||
        !(r[2] > 0)) {
      mju_warning("origami.lattice: bar %d is malformed", e);
      free(buf);
      lattice_free(L);
      return NULL;
    }
  }
  L->hnode = (int*)malloc(sizeof(int) * 4 * nh + 1);
  L->h_kb = (mjtNum*)malloc(sizeof(mjtNum) * nh + 1);
  L->h_l0 = (mjtNum*)malloc(sizeof(mjtNum) * nh + 1);
  L->h_K = (mjtNum*)malloc(sizeof(mjtNum) * nh + 1);
  L->h_phi0 = (mjtNum*)malloc(sizeof(mjtNum) * nh + 1);
  L->h_ch = (int*)malloc(sizeof(int) * nh + 1);
  L->h_w = (mjtNum*)malloc(sizeof(mjtNum) * nh + 1);
  L->tanh_u = (mjtNum*)calloc(m->nu + 1, sizeof(mjtNum));
  L->model_nu = m->nu;
  parse_numbers(shinges, buf, nhnum);
  for (int h = 0; h < nh; h++) {
    const mjtNum* r = buf + NHINGE_FIELDS * h;
    for (int c = 0; c < 4; c++) {
      L->hnode[4 * h + c] = (int)r[c];
      if (r[c] < 0 || r[c] >= n) {
        mju_warning("origami.lattice: hinge %d node out of range", h);
        free(buf);
        lattice_free(L);
        return NULL;
      }
    }
    L->h_kb[h] = r[4];
    L->h_l0[h] = r[5];
    L->h_K[h] = r[4] * r[5];
    L->h_phi0[h] = r[6];
    L->h_ch[h] = (int)r[7];
    L->h_w[h] = L->h_ch[h] < 0 ? 0.0 : r[8];
    if (L->h_ch[h] >= m->nu) {
      mju_warning("origami.lattice: hinge %d reads actuator %d but nu = %d", h, L->h_ch[h],
                  (int)m->nu);
      free(buf);
      lattice_free(L);
      return NULL;
    }
  }
  free(buf);
  L->sensor_hinge = (int*)malloc(sizeof(int) * L->nsensor + 1);
  mjtNum* sb = (mjtNum*)malloc(sizeof(mjtNum) * L->nsensor + 1);
  parse_numbers(ssens, sb, L->nsensor);
  for (int s = 0; s < L->nsensor; s++) {
    L->sensor_hinge[s] = (int)sb[s];
    if (sb[s] < 0 || sb[s] >= nh) {
      mju_warning("origami.lattice: sensor %d names hinge %d of %d", s, (int)sb[s], nh);
      free(sb);
      lattice_free(L);
      return NULL;
    }
  }
  free(sb);
  L->zeta = strtod(config(m, instance, "zeta"), NULL);
  L->bar_current = strcmp(config(m, instance, "bar_law"), "rest") != 0;
  L->hinge_current = strcmp(config(m, instance, "hinge_law"), "current") == 0;
  L->hinge_forces = strcmp(config(m, instance, "hinge_forces"), "off") != 0;
  L->damping_node = strcmp(config(m, instance, "damping_law"), "node") == 0;
  return L;
}

// L made to serve model m (this mjData's previous model was another one): when m's config
// block is the one L was parsed from (the N equal models of a vector env), only the
// node bindings are re-read; else everything is parsed anew. The result equals
// lattice_new(m, instance) either way. Returns the Lattice to use (NULL on error).
static Lattice* lattice_rebind(Lattice* L, const mjModel* m, int instance) {
  const char* block;
  int nattr = attr_block(m, instance, &block);
  if (L->nattr >= 0 && nattr == L->nattr && m->nu == L->model_nu &&
      memcmp(block, L->attr, nattr) == 0) {
    L->model = m;
    if (bind_nodes(L, m) == 0) return L;
  }
  lattice_free(L);
  return lattice_new(m, instance);
}

static void gather(const Lattice* L, const mjData* d, int with_velocity) {
  for (int t = 0; t < 3 * L->nnode; t++) {
    int q = L->qadr[t];
    L->x[t] = L->ref[t] + (q >= 0 ? d->qpos[q] : 0.0);
    if (with_velocity) {
      int v = L->vadr[t];
      L->v[t] = v >= 0 ? d->qvel[v] : 0.0;
    }
  }
}

// Dihedral angle of the hinge with nodes nd at x, continuous near the reference in `st`
// (st[0] = previous angle phi_r, (st[1], st[2]) = a vector at angle phi_r - pi of any
// length), updated in place.
//
// With n1 = e x (x_i - x_j), n2 = (x_l - x_j) x e, theta = phi - pi = atan2(Y, X) for
// Y = (n1 x n2).e and X = |e| n1.n2 (both scaled by |e| |n1| |n2|, which atan2 ignores).
// Rotating (X, Y) by -theta_r gives the increment d = theta - theta_r directly; it is
// small between evaluations (|t| < 0.01: a crease turning less than 0.01 rad per force
// evaluation), where atan(t) is a four-term odd polynomial, so libm's atan2 is only called
// after large jumps (a reset, a set state, a violent snap).
// The new reference direction is (X, Y) itself: its length does not matter.
static inline mjtNum increment_angle(mjtNum* restrict st, mjtNum X, mjtNum Y) {
  const mjtNum cr = st[1], sr = st[2];
  const mjtNum Yr = Y * cr - X * sr, Xr = X * cr + Y * sr;
  mjtNum d;
  if (Xr > 0 && fabs(Yr) < 0.01 * Xr) {
    // atan(t) = t - t^3/3 + t^5/5 - t^7/7 + O(t^9): the remainder is < 1.2e-19 rad here
    const mjtNum t = Yr / Xr, t2 = t * t;
    d = t * ((1.0 - t2 * (1.0 / 3)) + (t2 * t2) * (1.0 / 5 - t2 * (1.0 / 7)));
  } else {
    d = atan2(Yr, Xr);  // in (-pi, pi]: the representative nearest to the reference
  }
  const mjtNum phi = st[0] + d;
  st[0] = phi;
  st[1] = X;
  st[2] = Y;
  return phi;
}

// the geometry shared by the sensor and force paths
#define HINGE_GEOMETRY                                                                   \
  const mjtNum* xi = x + 3 * nd[0];                                                      \
  const mjtNum* xj = x + 3 * nd[1];                                                      \
  const mjtNum* xk = x + 3 * nd[2];                                                      \
  const mjtNum* xl = x + 3 * nd[3];                                                      \
  const mjtNum e0 = xk[0] - xj[0], e1 = xk[1] - xj[1], e2 = xk[2] - xj[2];               \
  const mjtNum a0 = xi[0] - xj[0], a1 = xi[1] - xj[1], a2 = xi[2] - xj[2];               \
  const mjtNum c0 = xl[0] - xj[0], c1 = xl[1] - xj[1], c2 = xl[2] - xj[2];               \
  const mjtNum m0 = e1 * a2 - e2 * a1, m1 = e2 * a0 - e0 * a2, m2 = e0 * a1 - e1 * a0;   \
  const mjtNum ee = e0 * e0 + e1 * e1 + e2 * e2;                                         \
  const mjtNum en = sqrt(ee);                                                            \
  const mjtNum ae = a0 * e0 + a1 * e1 + a2 * e2, ce = c0 * e0 + c1 * e1 + c2 * e2;       \
  /* theta = atan2(-|e| (n1.c), n1.n2): (n1 x n2).e = -|e|^2 n1.c and Binet-Cauchy */     \
  /* n1.n2 = (e.c)(a.e) - |e|^2 (a.c), so n2 is not needed for the angle */              \
  const mjtNum Y = -en * (m0 * c0 + m1 * c1 + m2 * c2);                                  \
  const mjtNum X = ce * ae - ee * (a0 * c0 + a1 * c1 + a2 * c2);

static inline mjtNum hinge_angle(const mjtNum* restrict x, const int* restrict nd,
                                 mjtNum* restrict st) {
  HINGE_GEOMETRY
  return increment_angle(st, X, Y);
}

static void reference_from_angle(mjtNum* st, mjtNum phi) {
  st[0] = phi;
  st[1] = cos(phi - PI_);
  st[2] = sin(phi - PI_);
}

// Two lanes of doubles (SSE2 on x86-64, NEON on arm64): the hinge force pass evaluates
// hinges in pairs, so the two dependency chains (sqrt, division, polynomial) overlap.
typedef double v2 __attribute__((vector_size(16)));

static inline v2 v2sqrt(v2 a) { return (v2){sqrt(a[0]), sqrt(a[1])}; }

// Angle, moment and forces of hinges ha and hb (two lanes), accumulated into f: the
// arithmetic of HINGE_GEOMETRY/increment_angle with the gradient (Eqs. 5.7-5.9) folded
// into the scatter (F_i = M dphi/dx_i, ...). With nb_lanes = 1 only hinge ha is applied.
// Returns the two excursions phi - phi_rest (rad).
static inline v2 hinge_force2(const Lattice* restrict L, const mjtNum* restrict x,
                              mjtNum* restrict f, mjtNum* restrict state, int ha, int hb,
                              v2 rest, int nb_lanes) {
  const int* na = L->hnode + 4 * ha;
  const int* nb = L->hnode + 4 * hb;
#define LD(node, c) ((v2){x[3 * na[node] + (c)], x[3 * nb[node] + (c)]})
  const v2 xj0 = LD(1, 0), xj1 = LD(1, 1), xj2 = LD(1, 2);
  const v2 e0 = LD(2, 0) - xj0, e1 = LD(2, 1) - xj1, e2 = LD(2, 2) - xj2;
  const v2 a0 = LD(0, 0) - xj0, a1 = LD(0, 1) - xj1, a2 = LD(0, 2) - xj2;
  const v2 c0 = LD(3, 0) - xj0, c1 = LD(3, 1) - xj1, c2 = LD(3, 2) - xj2;
#undef LD
  const v2 m0 = e1 * a2 - e2 * a1, m1 = e2 * a0 - e0 * a2, m2 = e0 * a1 - e1 * a0;
  const v2 ee = e0 * e0 + e1 * e1 + e2 * e2;
  const v2 en = v2sqrt(ee);
  const v2 ae = a0 * e0 + a1 * e1 + a2 * e2, ce = c0 * e0 + c1 * e1 + c2 * e2;
  const v2 Y = -en * (m0 * c0 + m1 * c1 + m2 * c2);
  const v2 X = ce * ae - ee * (a0 * c0 + a1 * c1 + a2 * c2);
  mjtNum* sa = state + 3 * ha;
  mjtNum* sb = state + 3 * hb;
  const v2 cr = {sa[1], sb[1]}, sr = {sa[2], sb[2]};
  const v2 Yr = Y * cr - X * sr, Xr = X * cr + Y * sr;
  const v2 t = Yr / Xr, t2 = t * t;
  v2 d = t * ((1.0 - t2 * (1.0 / 3)) + (t2 * t2) * (1.0 / 5 - t2 * (1.0 / 7)));
  for (int k = 0; k < 2; k++) {  // rare: a large increment takes the exact atan2
    if (!(Xr[k] > 0 && fabs(Yr[k]) < 0.01 * Xr[k])) d[k] = atan2(Yr[k], Xr[k]);
  }
  const v2 phi = (v2){sa[0], sb[0]} + d;
  const v2 K = L->hinge_current ? (v2){L->h_kb[ha], L->h_kb[hb]} * en
                                : (v2){L->h_K[ha], L->h_K[hb]};
  const v2 exc = phi - rest;
  const v2 M = -K * exc;
  const v2 n0 = c1 * e2 - c2 * e1, n1 = c2 * e0 - c0 * e2, n2 = c0 * e1 - c1 * e0;
  const v2 mm = m0 * m0 + m1 * m1 + m2 * m2, nn = n0 * n0 + n1 * n1 + n2 * n2;
  const v2 inv = 1.0 / (mm * nn * ee);
  const v2 inv_ee = mm * nn * inv;
  const v2 s1 = -M * en * nn * ee * inv;  // F_i = s1 * n1
  const v2 s2 = -M * en * mm * ee * inv;  // F_l = s2 * n2
  const v2 si = ae * inv_ee, sl = ce * inv_ee;
  const v2 wj = 1.0 - si, wl = 1.0 - sl;
  const v2 Fi0 = s1 * m0, Fi1 = s1 * m1, Fi2 = s1 * m2;
  const v2 Fl0 = s2 * n0, Fl1 = s2 * n1, Fl2 = s2 * n2;
  const v2 Fj0 = -(wj * Fi0 + wl * Fl0), Fj1 = -(wj * Fi1 + wl * Fl1), Fj2 = -(wj * Fi2 + wl * Fl2);
  const v2 Fk0 = -(si * Fi0 + sl * Fl0), Fk1 = -(si * Fi1 + sl * Fl1), Fk2 = -(si * Fi2 + sl * Fl2);
  for (int k = 0; k < nb_lanes; k++) {
    const int* nd = k ? nb : na;
    mjtNum* st = k ? sb : sa;
    st[0] = phi[k];
    st[1] = X[k];
    st[2] = Y[k];
    mjtNum* fi = f + 3 * nd[0];
    mjtNum* fj = f + 3 * nd[1];
    mjtNum* fk = f + 3 * nd[2];
    mjtNum* fl = f + 3 * nd[3];
    fi[0] += Fi0[k]; fi[1] += Fi1[k]; fi[2] += Fi2[k];
    fj[0] += Fj0[k]; fj[1] += Fj1[k]; fj[2] += Fj2[k];
    fk[0] += Fk0[k]; fk[1] += Fk1[k]; fk[2] += Fk2[k];
    fl[0] += Fl0[k]; fl[1] += Fl1[k]; fl[2] += Fl2[k];
  }
  return exc;
}

// The worst bar (largest |strain|) and crease (largest |phi - phi_rest|) of the evaluation
// just made, found again from x and the stored angles: only needed when the watch trips.
static void worst_elements(const Lattice* L, const mjtNum* x, const mjtNum* state,
                           int nh, mjtNum* health) {
  mjtNum ws = -1, we = -1;
  for (int e = 0; e < L->nbar; e++) {
    const mjtNum* xp = x + 3 * L->bar_p[e];
    const mjtNum* xq = x + 3 * L->bar_q[e];
    mjtNum dx = xq[0] - xp[0], dy = xq[1] - xp[1], dz = xq[2] - xp[2];
    mjtNum strain = sqrt(dx * dx + dy * dy + dz * dz) * L->bar_inv_l0[e] - 1.0;
    if (!(fabs(strain) <= ws)) {  // a NaN is the worst
      ws = strain != strain ? INFINITY : fabs(strain);
      health[HEALTH_BAR] = e;
      health[HEALTH_STRAIN] = strain;
    }
  }
  for (int h = 0; h < nh; h++) {
    mjtNum exc = state[3 * h] - (L->h_phi0[h] + L->h_w[h] * L->tanh_u[L->h_ch[h] + 1]);
    if (!(fabs(exc) <= we)) {
      we = exc != exc ? INFINITY : fabs(exc);
      health[HEALTH_HINGE] = h;
      health[HEALTH_EXCURSION] = exc;
    }
  }
}

// Latch the divergence record if this evaluation is past a bound (see HEALTH_*). `finite`
// is whether every bar length and crease excursion was finite; max_strain and max_exc are
// the largest |strain| and |excursion| among the finite ones.
__attribute__((unused)) static void watch(const mjModel* m, const mjData* d,
                                          const Lattice* L, const mjtNum* x,
                                          const mjtNum* state, int nh, int finite,
                                          mjtNum max_strain, mjtNum max_exc) {
  mjtNum* health = (mjtNum*)state + 3 * L->nhinge;
  if (!finite) max_strain = max_exc = INFINITY;
  if (max_strain > health[HEALTH_MAX_STRAIN]) health[HEALTH_MAX_STRAIN] = max_strain;
  if (max_exc > health[HEALTH_MAX_EXCURSION]) health[HEALTH_MAX_EXCURSION] = max_exc;
  if (health[HEALTH_STATUS] != 0) return;  // the first trip is the one reported
  const mjtNum bound_s = L->strain_adr >= 0 ? m->numeric_data[L->strain_adr] : INFINITY;
  const mjtNum bound_e = L->excursion_adr >= 0 ? m->numeric_data[L->excursion_adr] : INFINITY;
  // `!(a <= b)`: a NaN bound trips at once rather than switching the watch off
  int status = !finite ? 3 : !(max_strain <= bound_s) ? 1 : !(max_exc <= bound_e) ? 2 : 0;
  if (!status) return;
  health[HEALTH_STATUS] = status;
  health[HEALTH_TIME] = d->time;
  worst_elements(L, x, state, nh, health);
}

static void compute_passive(const mjModel* m, mjData* d, Lattice* L, mjtNum* state) {
  int n = L->nnode;
  gather(L, d, L->zeta > 0);
  mjtNum* f = L->f;
  memset(f, 0, sizeof(mjtNum) * 3 * n);
  const mjtNum* x = L->x;
  const mjtNum* v = L->v;
  // the watch: the largest |strain| and |excursion|, and sums that turn non-finite if
  // any bar length or excursion does (a non-finite node position shows in its bars;
  // velocities are MuJoCo's BADQVEL check). Branch-free, off the critical path.
  WATCHED(mjtNum max_strain = 0; mjtNum lsum = 0;)
  for (int e = 0; e < L->nbar; e++) {
    int p = 3 * L->bar_p[e], q = 3 * L->bar_q[e];
    mjtNum dx = x[q] - x[p], dy = x[q + 1] - x[p + 1], dz = x[q + 2] - x[p + 2];
    mjtNum l = sqrt(dx * dx + dy * dy + dz * dz);
    WATCHED(const mjtNum as = fabs(l * L->bar_inv_l0[e] - 1.0);
            max_strain = as > max_strain ? as : max_strain;
            lsum += l;)
    mjtNum ls = L->bar_current ? l : L->bar_l0[e];
    mjtNum ks = L->bar_ea[e] / ls;
    mjtNum s = ks * (l - L->bar_l0[e]) / l;
    mjtNum fx = s * dx, fy = s * dy, fz = s * dz;  // on p; -g on q
    mjtNum gx, gy, gz;
    if (L->zeta > 0 && L->damping_node) {
      // Appendix C.1's myode: each end damped with its own node's mass
      const mjtNum cp = L->zeta * sqrt(ks * L->mass[p / 3]);
      const mjtNum cq = L->zeta * sqrt(ks * L->mass[q / 3]);
      const mjtNum dvx = v[q] - v[p], dvy = v[q + 1] - v[p + 1], dvz = v[q + 2] - v[p + 2];
      gx = fx + cq * dvx; gy = fy + cq * dvy; gz = fz + cq * dvz;
      fx += cp * dvx; fy += cp * dvy; fz += cp * dvz;
    } else {
      if (L->zeta > 0) {
        mjtNum cd = L->zeta * sqrt(ks * 0.5 * (L->mass[p / 3] + L->mass[q / 3]));  // c/2
        fx += cd * (v[q] - v[p]);
        fy += cd * (v[q + 1] - v[p + 1]);
        fz += cd * (v[q + 2] - v[p + 2]);
      }
      gx = fx; gy = fy; gz = fz;
    }
    f[p] += fx; f[p + 1] += fy; f[p + 2] += fz;
    f[q] -= gx; f[q + 1] -= gy; f[q + 2] -= gz;
  }

  // hinge forces (Eqs. 5.4-5.9, 5.14); tanh of each input once per evaluation
  const int nh = L->hinge_forces ? L->nhinge : 0;
  // slot 0 holds tanh = 0 for unactuated hinges (weight 0 too), so no branch per hinge
  L->tanh_u[0] = 0.0;
  for (int c = 0; c < m->nu; c++) L->tanh_u[c + 1] = tanh(d->ctrl[c]);
  WATCHED(v2 max_exc = {0, 0}; v2 esum = {0, 0};)
  for (int h = 0; h < nh; h += 2) {
    const int hb = h + 1 < nh ? h + 1 : h;  // an odd last hinge pairs with itself, once
    const v2 rest = {L->h_phi0[h] + L->h_w[h] * L->tanh_u[L->h_ch[h] + 1],
                     L->h_phi0[hb] + L->h_w[hb] * L->tanh_u[L->h_ch[hb] + 1]};
    const v2 exc = hinge_force2(L, x, f, state, h, hb, rest, hb == h ? 1 : 2);
    WATCHED(const v2 ae = {fabs(exc[0]), fabs(exc[1])};
            max_exc[0] = ae[0] > max_exc[0] ? ae[0] : max_exc[0];
            max_exc[1] = ae[1] > max_exc[1] ? ae[1] : max_exc[1];
            esum += exc;)
    (void)exc;
  }

  for (int t = 0; t < 3 * n; t++) {
    int dof = L->vadr[t];
    if (dof >= 0) d->qfrc_passive[dof] += f[t];
  }
  WATCHED(watch(m, d, L, x, state, nh, isfinite(lsum + esum[0] + esum[1]), max_strain,
                max_exc[0] > max_exc[1] ? max_exc[0] : max_exc[1]);)
}

static int lattice_nstate(const mjModel* m, int instance) {
  const char* s = mj_getPluginConfig(m, instance, "hinges");
  return (s ? 3 * (count_numbers(s) / NHINGE_FIELDS) : 0) + NHEALTH;
}

static int lattice_nsensordata(const mjModel* m, int instance, int sensor_id) {
  const char* s = mj_getPluginConfig(m, instance, "sensors");
  return s ? count_numbers(s) : 0;
}

static int lattice_init(const mjModel* m, mjData* d, int instance) {
  Lattice* L = lattice_new(m, instance);
  if (!L) return -1;
  L->owner = d;
  d->plugin_data[instance] = (uintptr_t)L;
  mjtNum* state = d->plugin_state + m->plugin_stateadr[instance];
  for (int h = 0; h < L->nhinge; h++) reference_from_angle(state + 3 * h, L->h_phi0[h]);
  memset(state + 3 * L->nhinge, 0, sizeof(mjtNum) * NHEALTH);
  return 0;
}

static void lattice_destroy(mjData* d, int instance) {
  Lattice* L = (Lattice*)d->plugin_data[instance];
  if (L && L->owner == d) lattice_free(L);  // another data's (a raw copy): not ours to free
  d->plugin_data[instance] = 0;
}

static void lattice_copy(mjData* dest, const mjModel* m, const mjData* src, int instance) {
  Lattice* L = lattice_new(m, instance);
  if (L) L->owner = dest;
  dest->plugin_data[instance] = (uintptr_t)L;
}

static void lattice_reset(const mjModel* m, mjtNum* plugin_state, void* plugin_data,
                          int instance) {
  Lattice* L = (Lattice*)plugin_data;
  if (!L) return;
  for (int h = 0; h < L->nhinge; h++) reference_from_angle(plugin_state + 3 * h, L->h_phi0[h]);
  memset(plugin_state + 3 * L->nhinge, 0, sizeof(mjtNum) * NHEALTH);
}

static void lattice_compute(const mjModel* m, mjData* d, int instance, int capability_bit) {
  Lattice* L = (Lattice*)d->plugin_data[instance];
  if (L && L->owner != d) {
    // another data's parameters and scratch, copied as a raw pointer (the struct holds no
    // state: the crease references are in plugin_state): this data's own, fresh
    L = lattice_new(m, instance);
    if (L) L->owner = d;
    d->plugin_data[instance] = (uintptr_t)L;
  }
  if (L && L->model != m) {
    // this mjData now serves another model of the same size (mujoco.rollout and
    // mujoco.batch do that with per-simulation models): re-read that model's parameters
    // (only its node bindings when its config is the same, see lattice_rebind)
    L = lattice_rebind(L, m, instance);
    if (L) L->owner = d;
    d->plugin_data[instance] = (uintptr_t)L;
  }
  if (!L) return;
  mjtNum* state = d->plugin_state + m->plugin_stateadr[instance];
  if (capability_bit & mjPLUGIN_PASSIVE) compute_passive(m, d, L, state);
  if ((capability_bit & mjPLUGIN_SENSOR) && L->nsensor) {
    // position-stage sensors run before the passive forces of the same mj_forward, so
    // they compute their own angles (an acceleration-stage sensor could reuse the passive
    // pass, but makes MuJoCo run mj_rnePostConstraint, which costs more than it saves)
    gather(L, d, 0);
    for (int s = 0; s < m->nsensor; s++) {
      if (m->sensor_type[s] != mjSENS_PLUGIN || m->sensor_plugin[s] != instance) continue;
      mjtNum* out = d->sensordata + m->sensor_adr[s];
      for (int t = 0; t < L->nsensor; t++) {
        int h = L->sensor_hinge[t];
        out[t] = hinge_angle(L->x, L->hnode + 4 * h, state + 3 * h);
      }
    }
  }
}

mjPLUGIN_LIB_INIT(origami_lattice) {
  mjpPlugin plugin;
  mjp_defaultPlugin(&plugin);
  plugin.name = ORIGAMI_LATTICE_NAME;
  plugin.capabilityflags = mjPLUGIN_PASSIVE | mjPLUGIN_SENSOR;
  plugin.nattribute = sizeof(kAttributes) / sizeof(kAttributes[0]);
  plugin.attributes = kAttributes;
  plugin.needstage = mjSTAGE_POS;
  plugin.nstate = lattice_nstate;
  plugin.nsensordata = lattice_nsensordata;
  plugin.init = lattice_init;
  plugin.destroy = lattice_destroy;
  plugin.copy = lattice_copy;
  plugin.reset = lattice_reset;
  plugin.compute = lattice_compute;
  mjp_registerPlugin(&plugin);
}
