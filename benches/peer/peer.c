// The MuJoCo peer's computed-torque controller and closed loop, in C so that the peer's cost is
// MuJoCo's and not Python's. Built and driven by scripts/bench-peer.py (its docstring explains the
// method); the model (MJCF) and every parameter come from there.
//
// cfg (doubles): x0[6], xf[6], tf, kp, kv, a[18] (the platform joints a_i in the platform frame)
// idx (ints):    platform qpos address, platform dof address, platform body id, number of actuators (6),
//                then the 6 top-joint site ids (on the upper leg bodies), the 6 platform site ids.
#include <math.h>
#include <string.h>

#include <mujoco/mujoco.h>

enum { X0 = 0, XF = 6, TF = 12, KP = 13, KV = 14, A = 15 };
enum { QPOS = 0, DOF = 1, BODY = 2 };

// s(τ) = 3τ² − 2τ³ and its τ-derivatives; held at the end, right-continuous (docs/model.md, "Cases").
static void desired(const double* cfg, double t, double x[6], double xd[6], double xdd[6]) {
  double tf = cfg[TF], tau = t / tf, s = 1, sd = 0, sdd = 0;
  if (tau < 1) {
    if (tau < 0) tau = 0;
    s = tau * tau * (3 - 2 * tau);
    sd = 6 * tau * (1 - tau) / tf;
    sdd = (6 - 12 * tau) / (tf * tf);
  }
  for (int k = 0; k < 6; k++) {
    double dx = cfg[XF + k] - cfg[X0 + k];
    x[k] = cfg[X0 + k] + s * dx;
    xd[k] = sd * dx;
    xdd[k] = sdd * dx;
  }
}

// Gaussian elimination with partial pivoting: solves a x = b (n×n, row-major), in place in b.
static int solve(int n, double* a, double* b) {
  for (int c = 0; c < n; c++) {
    int p = c;
    for (int r = c + 1; r < n; r++)
      if (fabs(a[n * r + c]) > fabs(a[n * p + c])) p = r;
    if (a[n * p + c] == 0) return 1;
    for (int k = 0; k < n; k++) {
      double t = a[n * c + k];
      a[n * c + k] = a[n * p + k];
      a[n * p + k] = t;
    }
    double t = b[c];
    b[c] = b[p];
    b[p] = t;
    for (int r = c + 1; r < n; r++) {
      double f = a[n * r + c] / a[n * c + c];
      for (int k = c; k < n; k++) a[n * r + k] -= f * a[n * c + k];
      b[r] -= f * b[c];
    }
  }
  for (int c = n - 1; c >= 0; c--) {
    for (int k = c + 1; k < n; k++) b[c] -= a[n * c + k] * b[k];
    b[c] /= a[n * c + c];
  }
  return 0;
}

// The platform's pose x = (p, c) and its rate (ṗ, ċ), with c = tan(θ/2)·axis = quat_vec / quat_w and
// ċ = H⁻¹ ω, H⁻¹ = ½ (I − [c]× + c cᵀ) (docs/model.md, "Rotation"). Also R and ω in the base frame.
static void pose_of(const mjModel* m, const mjData* d, const int* idx, double x[6], double xd[6],
                    double R[9], double w[3]) {
  const double* q = d->qpos + idx[QPOS];
  const double* v = d->qvel + idx[DOF];
  mju_quat2Mat(R, q + 3);
  mju_mulMatVec3(w, R, v + 3);  // the free joint's angular velocity is in the body frame
  double c[3] = {q[4] / q[3], q[5] / q[3], q[6] / q[3]}, cw[3];
  mju_cross(cw, c, w);
  double cdw = mju_dot3(c, w);
  for (int k = 0; k < 3; k++) {
    x[k] = q[k];
    x[3 + k] = c[k];
    xd[k] = v[k];
    xd[3 + k] = 0.5 * (w[k] - cw[k] + c[k] * cdw);
  }
}

// The platform's acceleration in MuJoCo's coordinates (linear in the base frame, angular in the body
// frame) that gives the pose acceleration xdd: ω̇ = H c̈ + Ḣ ċ, Ḣ ċ = −2 (c·ċ) ω / (1 + cᵀc).
static void twist_rate(const double x[6], const double xd[6], const double xdd[6], const double R[9],
                       const double w[3], double out[6]) {
  const double* c = x + 3;
  double cc = 1 + mju_dot3(c, c), cxa[3], wd[3];
  mju_cross(cxa, c, xdd + 3);
  double ccd = mju_dot3(c, xd + 3);
  for (int k = 0; k < 3; k++) {
    out[k] = xdd[k];
    wd[k] = (2 * (xdd[3 + k] + cxa[k]) - 2 * ccd * w[k]) / cc;
  }
  mju_mulMatTVec3(out + 3, R, wd);
}

// The rigid law: the leg forces that give the platform the twist rate `target` if the loops were
// rigid, from MuJoCo's own kinematics and inverse dynamics. The legs' accelerations follow from
// the connect constraints, Jc q̈ = −J̇c q̇ (Jc, J̇c: the top-joint site's Jacobian minus the platform
// site's, from mj_jacSite and mj_jacDot); then M q̈ + c (mj_rne) = B f + Jcᵀ λ, 24 equations in the six
// leg forces f and the 18 constraint forces λ.
static int rigid_forces(const mjModel* m, mjData* d, const int* idx, const double target[6], double f[6]) {
  enum { NV = 24, NC = 18 };
  int pd = idx[DOF], legs[NC], nl = 0;
  if (m->nv != NV || m->nu != 6) return 1;
  for (int j = 0; j < NV; j++)
    if (j < pd || j >= pd + 6) legs[nl++] = j;
  double Jc[NC * NV], Jd[NC], j1[3 * NV], j2[3 * NV];
  for (int i = 0; i < 6; i++) {
    int s1 = idx[4 + i], s2 = idx[10 + i];
    mj_jacSite(m, d, j1, NULL, s1);
    mj_jacSite(m, d, j2, NULL, s2);
    for (int k = 0; k < 3 * NV; k++) Jc[3 * i * NV + k] = j1[k] - j2[k];
    mj_jacDot(m, d, j1, NULL, d->site_xpos + 3 * s1, m->site_bodyid[s1]);
    mj_jacDot(m, d, j2, NULL, d->site_xpos + 3 * s2, m->site_bodyid[s2]);
    for (int k = 0; k < 3; k++) {
      Jd[3 * i + k] = 0;
      for (int j = 0; j < NV; j++) Jd[3 * i + k] += (j1[NV * k + j] - j2[NV * k + j]) * d->qvel[j];
    }
  }
  double A[NC * NC], qacc[NV], rhs[NC];
  for (int r = 0; r < NC; r++) {
    rhs[r] = -Jd[r];
    for (int k = 0; k < 6; k++) rhs[r] -= Jc[r * NV + pd + k] * target[k];
    for (int c = 0; c < NC; c++) A[r * NC + c] = Jc[r * NV + legs[c]];
  }
  if (solve(NC, A, rhs)) return 1;
  for (int c = 0; c < NC; c++) qacc[legs[c]] = rhs[c];
  for (int k = 0; k < 6; k++) qacc[pd + k] = target[k];
  double tau[NV], G[NV * NV];
  mju_copy(d->qacc, qacc, NV);
  mj_rne(m, d, 1, tau);
  mju_zero(G, NV * NV);
  for (int j = 0; j < 6; j++) {  // the actuators' moment arms: a motor on joint trnid with its gear
    int dof = m->jnt_dofadr[m->actuator_trnid[2 * j]];
    G[dof * NV + j] = m->actuator_gear[6 * j];
  }
  for (int r = 0; r < NC; r++)
    for (int j = 0; j < NV; j++) G[j * NV + 6 + r] = Jc[r * NV + j];
  if (solve(NV, G, tau)) return 1;
  mju_copy(f, tau, 6);
  return 0;
}

// The soft law: the leg forces that give the platform the twist rate `target` in MuJoCo's own
// (soft) constrained dynamics. With equality constraints only, that is a linear solve, so the
// platform's acceleration is affine in the actuator forces: the forward pass at zero force (already
// done, its acceleration in a0) and six of the acceleration stage alone at unit forces give the map.
static int soft_forces(const mjModel* m, mjData* d, const int* idx, const double a0[6], const double target[6],
                       double f[6]) {
  double map[36];
  for (int j = 0; j < 6; j++) {
    mju_zero(d->ctrl, m->nu);
    d->ctrl[j] = 1;
    mj_forwardSkip(m, d, mjSTAGE_VEL, 1);
    for (int k = 0; k < 6; k++) map[6 * k + j] = d->qacc[idx[DOF] + k] - a0[k];
  }
  for (int k = 0; k < 6; k++) f[k] = target[k] - a0[k];
  return solve(6, map, f);
}

// Sets d->ctrl to the computed-torque leg forces at d->time, by the rigid (law 0) or the soft (law 1)
// law, and writes them to f (may be NULL). The rigid law needs only the position and velocity stages,
// which the caller has computed (mj_step1 or mj_forward); the soft law runs its own forward passes.
// Returns the largest loop-closure violation |site1 − site2| at this state, or −1 if the law's linear
// system is singular.
double peer_control(const mjModel* m, mjData* d, const double* cfg, const int* idx, int law, double* f) {
  double xd_[6], xdd_[6], x_[6], x[6], xd[6], R[9], w[3], cmd[6], target[6], a0[6], out[6];
  desired(cfg, d->time, x_, xd_, xdd_);
  pose_of(m, d, idx, x, xd, R, w);
  for (int k = 0; k < 6; k++)  // eq 21: F' = ẍ_d + K_v ė + K_p e in the pose coordinates
    cmd[k] = xdd_[k] + cfg[KV] * (xd_[k] - xd[k]) + cfg[KP] * (x_[k] - x[k]);
  twist_rate(x, xd, cmd, R, w, target);
  if (law) {
    mju_zero(d->ctrl, m->nu);
    mj_forward(m, d);
    mju_copy(a0, d->qacc + idx[DOF], 6);
  }
  double violation = 0;
  for (int i = 0; i < 6; i++) {
    double e[3];
    mju_sub3(e, d->site_xpos + 3 * idx[4 + i], d->site_xpos + 3 * idx[10 + i]);
    double r = mju_norm3(e);
    if (r > violation) violation = r;
  }
  if (law ? soft_forces(m, d, idx, a0, target, out) : rigid_forces(m, d, idx, target, out)) return -1;
  mju_copy(d->ctrl, out, m->nu);
  if (f) mju_copy(f, out, 6);
  return violation;
}

// The largest distance between the actual top joints p + R a_i and the planned ones p_d + R_d a_i.
static double top_error(const mjModel* m, const mjData* d, const double* cfg, const int* idx) {
  double x_[6], xd_[6], xdd_[6], Rd[9], R[9], worst = 0;
  desired(cfg, d->time, x_, xd_, xdd_);
  const double* c = x_ + 3;
  double quat[4] = {1, c[0], c[1], c[2]};
  mju_normalize4(quat);
  mju_quat2Mat(Rd, quat);
  mju_quat2Mat(R, d->qpos + idx[QPOS] + 3);
  for (int i = 0; i < 6; i++) {
    double pa[3], pd[3], e = 0;
    mju_mulMatVec3(pa, R, cfg + A + 3 * i);
    mju_mulMatVec3(pd, Rd, cfg + A + 3 * i);
    for (int k = 0; k < 3; k++) {
      double dk = (d->qpos[idx[QPOS] + k] + pa[k]) - (x_[k] + pd[k]);
      e += dk * dk;
    }
    if (e > worst) worst = e;
  }
  return sqrt(worst);
}

// Runs n steps of the closed loop (control at the step's start, held over it). The rigid law runs
// between mj_step1 and mj_step2, as MuJoCo intends for control; RK4 cannot be split, so there it is
// mj_step1, the law, mj_step (which repeats the position and velocity stages). Writes
// the max top-joint error and the max loop-closure violation over the run to out[0], out[1]
// (track = 0 skips the error, for timing). Returns 0, or 1 if the control map became singular.
int peer_run(const mjModel* m, mjData* d, const double* cfg, const int* idx, int law, int n, int track,
             double* out) {
  double err = track ? top_error(m, d, cfg, idx) : 0, viol = 0;
  for (int s = 0; s < n; s++) {
    int split = !law && m->opt.integrator != mjINT_RK4;
    if (!law) mj_step1(m, d);
    double v = peer_control(m, d, cfg, idx, law, NULL);
    if (v < 0) return 1;
    if (v > viol) viol = v;
    if (split)
      mj_step2(m, d);
    else
      mj_step(m, d);
    if (track) {
      double e = top_error(m, d, cfg, idx);
      if (e > err || e != e) err = e;
    }
  }
  out[0] = err;
  out[1] = viol;
  return 0;
}

// n plain mj_step calls at the current ctrl: the physics alone, without the controller.
void peer_steps(const mjModel* m, mjData* d, int n) {
  for (int s = 0; s < n; s++) mj_step(m, d);
}
