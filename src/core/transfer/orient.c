/* The coarse stage of the slave's orientation (twinalign/transfer.h, ta_tx_orient): INS1's and
 * the slave's rotation rates and specific forces paired at every record the slave has reached,
 * summed, and Wahba's problem solved on their centred sums. */
#include <string.h>

#include "filter/filter_internal.h"
#include "math/earth.h"
#include "math/numeric.h"
#include "math/rotation.h"
#include "math/wahba.h"
#include "transfer/transfer_internal.h"

#define TX_ORIENT_MIN_PAIRS 100      /* pairs before the first solve */
#define TX_ORIENT_SOLVE_US 1000000   /* a solve at most once per second of records */
#define TX_ORIENT_MARGIN 6           /* decided when every axis's predicted 1-sigma is this many
                                        times below the fine filter's prior (init_mis_sigma_deg;
                                        0.5 deg by default) */
#define TX_ORIENT_MAX_FIT TA_R(0.33) /* the rates' rms residual over their spread: above it the
                                        two streams do not turn as one rigid body */
#define TX_ORIENT_MAX_STEP_US 500000 /* no rate across a longer step between records */
#define TX_ORIENT_PAIR_US 90000      /* a pair spans at least this (a 10 Hz master's records;
                                        a faster one's are joined): the residuals of pairs closer
                                        in time are correlated (lag, lever arm), and counted as
                                        independent they made the predicted sigma 20 times too
                                        small at 200 Hz (a 6 deg error at a predicted 0.3) */
#define TX_ORIENT_REACH 2            /* a calibration that started within this many of its prior's
                                        sigmas of the orientation found goes on (car_swing's 2.7
                                        deg at 3 deg: its second-order terms are 1 % of it);
                                        beyond, it restarts from it */

void ta_tx_orient_reset(ta_tx *f)
{
    memset(&f->orient, 0, sizeof f->orient);
    f->orient.q[0] = 1;
    f->orient.state = f->cfg.orientation == TA_TX_ORIENT_NOMINAL ? TA_TX_ORIENT_GIVEN
                                                                 : TA_TX_ORIENT_SEARCHING;
}

/* lag: the pair follows the last one (its products with it are summed too) */
static void add_pair(ta_tx_orient *o, int g, const ta_real a[3], const ta_real b[3], int lag)
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        o->s1[g][i] += a[i];
        o->s2[g][i] += b[i];
        o->s11[g] += a[i] * a[i];
        for (j = 0; j < 3; ++j) {
            o->s12[g][i][j] += a[i] * b[j];
            o->s22[g][i][j] += b[i] * b[j];
            if (lag) {
                o->l12[g][i][j] += a[i] * o->b_prev[g][j];
                o->l21[g][i][j] += o->a_prev[g][i] * b[j];
            }
        }
        if (lag) {
            o->l11[g] += a[i] * o->a_prev[g][i];
            o->l22[g] += b[i] * o->b_prev[g][i];
        }
    }
    memcpy(o->a_prev[g], a, sizeof o->a_prev[g]);
    memcpy(o->b_prev[g], b, sizeof o->b_prev[g]);
}

/* How much a pair's residual repeats in the next (their lag-one correlation, from the lag-one
 * sums about the means, as an AR(1)): the predicted variance is (1 + rho) / (1 - rho) times
 * what independent pairs would give. A smooth error (a lever arm's centripetal term, a lag)
 * has rho near 1, white noise 0; a negative rho (noise differenced twice) is taken as 0. */
static ta_real inflation(const ta_tx_orient *o, int g, const ta_mat3 *r, ta_real ss)
{
    const ta_real inv = 1 / o->n, nl = o->n_lag;
    ta_real m1[3], m2[3], lag, rho;
    int i, j;
    if (!(nl > 0) || !(ss > 0)) {
        return 1;
    }
    for (i = 0; i < 3; ++i) {
        m1[i] = o->s1[g][i] * inv;
        m2[i] = o->s2[g][i] * inv;
    }
    lag = o->l11[g] + o->l22[g] - nl * (m1[0] * m1[0] + m1[1] * m1[1] + m1[2] * m1[2]) -
          nl * (m2[0] * m2[0] + m2[1] * m2[1] + m2[2] * m2[2]);
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            lag -= r->m[i][j] * (o->l12[g][i][j] + o->l21[g][i][j] - 2 * nl * m1[i] * m2[j]);
        }
    }
    rho = (lag / nl) / (ss / o->n);
    rho = rho < 0 ? 0 : (rho > TA_R(0.99) ? TA_R(0.99) : rho);
    return (1 + rho) / (1 - rho);
}

/* Group g's centred sums: B = sum (a - a_mean)(b - b_mean)^T, A2 the same of b, and the spread
 * of a, sum |a - a_mean|^2. */
static ta_real centred(const ta_tx_orient *o, int g, ta_real b[3][3], ta_real a2[3][3])
{
    const ta_real inv = 1 / o->n;
    ta_real tr1 = o->s11[g];
    int i, j;
    for (i = 0; i < 3; ++i) {
        tr1 -= o->s1[g][i] * o->s1[g][i] * inv;
        for (j = 0; j < 3; ++j) {
            b[i][j] = o->s12[g][i][j] - o->s1[g][i] * o->s2[g][j] * inv;
            a2[i][j] = o->s22[g][i][j] - o->s2[g][i] * o->s2[g][j] * inv;
        }
    }
    return tr1 > 0 ? tr1 : 0;
}

/* sum |a - R b|^2 of group g from its centred sums: tr1 + tr(A2) - 2 tr(R^T B). */
static ta_real residual(const ta_mat3 *r, const ta_real b[3][3], const ta_real a2[3][3], ta_real tr1)
{
    ta_real ss = tr1 + a2[0][0] + a2[1][1] + a2[2][2];
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            ss -= 2 * r->m[i][j] * b[i][j];
        }
    }
    return ss > 0 ? ss : 0;
}

void ta_tx_orient_solve(ta_tx *f)
{
    ta_tx_orient *o = &f->orient;
    /* one group's centred sums at a time, made again where needed (18 products): an ECU's
     * stack holds the frame, the bus layer's on top of it */
    ta_real b[3][3], a2[3][3], tr1[2], w[2], bw[3][3], q[4], var[2], ss[2], info[4][4];
    ta_mat3 r;
    ta_real lmin;
    int g, i, j, k, pass;
    if (!o->solve_due || o->state != TA_TX_ORIENT_SEARCHING) {
        return;
    }
    o->solve_due = 0;
    for (g = 0; g < 2; ++g) {
        tr1[g] = centred(o, g, b, a2);
        /* first pass: each group by its spread (a unit-free start) */
        w[g] = tr1[g] + a2[0][0] + a2[1][1] + a2[2][2];
        w[g] = w[g] > 0 ? 1 / w[g] : 0;
    }
    if (!(w[0] > 0)) {
        return;   /* no rotation at all yet */
    }
    for (pass = 0; pass < 2; ++pass) {
        memset(bw, 0, sizeof bw);
        for (g = 0; g < 2; ++g) {
            (void)centred(o, g, b, a2);
            for (i = 0; i < 3; ++i) {
                for (j = 0; j < 3; ++j) {
                    bw[i][j] += w[g] * b[i][j];
                }
            }
        }
        (void)ta_wahba((const ta_real(*)[3])bw, q);
        ta_quat_to_dcm(q, &r);
        for (g = 0; g < 2; ++g) {   /* second pass: by the residual's variance per component */
            (void)centred(o, g, b, a2);
            ss[g] = residual(&r, (const ta_real(*)[3])b, (const ta_real(*)[3])a2, tr1[g]);
            var[g] = ss[g] / (3 * o->n);
            w[g] = var[g] > 0 && tr1[g] > 0 ? 1 / var[g] : 0;
        }
    }
    o->fit = tr1[0] > 0 ? ta_sqrt(var[0] * 3 * o->n / tr1[0]) : 1;
    /* the information about a small rotation e (a = exp([e x]) R b): sum over the pairs of
     * [Rb x]^T [Rb x] / var = (tr(A2) I - R A2 R^T) / var */
    memset(info, 0, sizeof info);
    for (g = 0; g < 2; ++g) {
        ta_real tr, wi;
        (void)centred(o, g, b, a2);
        tr = a2[0][0] + a2[1][1] + a2[2][2];
        wi = w[g] / inflation(o, g, &r, ss[g]);   /* the information, not the fit's weight */
        for (i = 0; i < 3; ++i) {
            ta_real ra[3];   /* row i of R A2 */
            for (j = 0; j < 3; ++j) {
                ra[j] = r.m[i][0] * a2[0][j] + r.m[i][1] * a2[1][j] + r.m[i][2] * a2[2][j];
            }
            for (j = 0; j < 3; ++j) {
                info[i][j] += wi * ((i == j ? tr : 0) -
                                      (ra[0] * r.m[j][0] + ra[1] * r.m[j][1] + ra[2] * r.m[j][2]));
            }
        }
    }
    ta_sym_eig(3, info, NULL);
    lmin = info[0][0];
    for (k = 1; k < 3; ++k) {
        lmin = info[k][k] < lmin ? info[k][k] : lmin;
    }
    o->sigma = lmin > 0 ? 1 / ta_sqrt(lmin) : TA_PI;
    if (o->fit <= TX_ORIENT_MAX_FIT && o->sigma * TX_ORIENT_MARGIN < f->cfg.init_mis_sigma_deg * DEG) {
        const ta_real *s0 = f->q_start;
        ta_real d[4], s, c;
        memcpy(o->q, q, sizeof o->q);
        o->state = TA_TX_ORIENT_FOUND;
        o->t_found_us = o->t1_prev_us;
        /* the mounting the calibration started from against it, q^-1 (x) q_start: from one
         * beyond its prior the fine filter ran outside its linearisation, and whatever its
         * mounting wandered to since, its biases, lever arm and time offset were fitted to a
         * wrong slave (a drone's: an accelerometer bias 100 mg off at a 1 mg sigma) */
        d[0] = q[0] * s0[0] + q[1] * s0[1] + q[2] * s0[2] + q[3] * s0[3];
        d[1] = q[0] * s0[1] - q[1] * s0[0] - q[2] * s0[3] + q[3] * s0[2];
        d[2] = q[0] * s0[2] + q[1] * s0[3] - q[2] * s0[0] - q[3] * s0[1];
        d[3] = q[0] * s0[3] - q[1] * s0[2] + q[2] * s0[1] - q[3] * s0[0];
        s = ta_sqrt(d[1] * d[1] + d[2] * d[2] + d[3] * d[3]);
        c = ta_fabs(d[0]);
        o->restart = 2 * ta_atan2(s, c) > TX_ORIENT_REACH * f->cfg.init_mis_sigma_deg * DEG;
    }
}

void ta_tx_orient_record(ta_tx *f, int64_t t1, const ta_ins_sample *m)
{
    ta_tx_orient *o = &f->orient;
    ta_mat3 c1;
    int i, k;
    if (o->state != TA_TX_ORIENT_SEARCHING) {
        return;
    }
    if (o->have_prev && t1 - o->t1_prev_us < TX_ORIENT_PAIR_US) {
        return;   /* joined to the next record's pair */
    }
    ta_attitude_dcm(m, &c1);
    if (o->have_prev && t1 - o->t1_prev_us <= TX_ORIENT_MAX_STEP_US &&
        ta_tx_hist_interp(f, o->t1_prev_us + (t1 - o->t1_prev_us) / 2, &f->sp) == 0) {
        const ta_real inv = TA_R(1e6) / ta_us_real(t1 - o->t1_prev_us);
        const ta_real g = ta_gravity(m->lat, m->alt);
        ta_real e[3][3], w1[3], f1n[3], f1[3], fb[3];
        ta_mat3 c2;
        for (i = 0; i < 3; ++i) {   /* E = C1_prev^T C1: the turn over the interval, in b1 */
            for (k = 0; k < 3; ++k) {
                e[i][k] = o->c1_prev[0][i] * c1.m[0][k] + o->c1_prev[1][i] * c1.m[1][k] +
                          o->c1_prev[2][i] * c1.m[2][k];
            }
            f1n[i] = (m->vel[i] - o->v1_prev[i]) * inv + (i == 2 ? g : 0);
        }
        w1[0] = (e[2][1] - e[1][2]) * TA_R(0.5) * inv;
        w1[1] = (e[0][2] - e[2][0]) * TA_R(0.5) * inv;
        w1[2] = (e[1][0] - e[0][1]) * TA_R(0.5) * inv;
        for (i = 0; i < 3; ++i) {   /* into b1 at the interval's middle (the mean attitude) */
            f1[i] = TA_R(0.5) * ((o->c1_prev[0][i] + c1.m[0][i]) * f1n[0] +
                                 (o->c1_prev[1][i] + c1.m[1][i]) * f1n[1] +
                                 (o->c1_prev[2][i] + c1.m[2][i]) * f1n[2]);
        }
        /* the slave's raw specific force: its compensated one (in n) back into b2, the
         * accelerometer bias estimate added back (it moves little over the history's reach) */
        ta_quat_to_dcm(f->sp.q, &c2);
        for (i = 0; i < 3; ++i) {
            fb[i] = c2.m[0][i] * f->sp.f_n[0] + c2.m[1][i] * f->sp.f_n[1] +
                    c2.m[2][i] * f->sp.f_n[2] + f->ba[i];
        }
        add_pair(o, 0, w1, f->sp.w_raw, o->paired);
        add_pair(o, 1, f1, fb, o->paired);
        o->n_lag += o->paired ? 1 : 0;
        o->n += 1;
        o->paired = 1;
    } else {
        o->paired = 0;
    }
    memcpy(o->c1_prev, c1.m, sizeof o->c1_prev);
    memcpy(o->v1_prev, m->vel, sizeof o->v1_prev);
    o->t1_prev_us = t1;
    o->have_prev = 1;
    /* on the time base settled: deciding before the coarse time search does (the fit test
     * refuses streams far apart in time, a moved base drops the pairs) found car_swing's turned
     * slaves 12 s sooner, but restarted the calibration mid-manoeuvre, and on the aircraft
     * drive that left dpsi overconfident (NEES 3.3 over 10 seeds, against 2.0) */
    if (o->n >= TX_ORIENT_MIN_PAIRS && t1 >= o->t_solve_us &&
        (f->cfg.time_offset_sigma_ms == 0 || f->coarse.state == TA_COARSE_FOUND)) {
        o->t_solve_us = t1 + TX_ORIENT_SOLVE_US;
        o->solve_due = 1;    /* solved after the records are served: not on the fusion's stack */
    }
}

int ta_tx_config_axes(ta_tx_config *cfg, const char *axes)
{
    static const char letters[6] = {'r', 'l', 'f', 'b', 'u', 'd'};
    ta_mat3 c;
    ta_real psi, theta, gamma;
    int j, k, used = 0;
    if (cfg == NULL || axes == NULL) {
        return TA_ERR_ARG;
    }
    memset(&c, 0, sizeof c);
    for (j = 0; j < 3; ++j) {   /* column j of C_b2^b1: where the slave's axis j points */
        for (k = 0; k < 6 && letters[k] != axes[j]; ++k) {
        }
        if (k == 6 || (used & (1 << (k / 2)))) {
            return TA_ERR_ARG;
        }
        used |= 1 << (k / 2);
        c.m[k / 2][j] = (k % 2) ? -1 : 1;
    }
    if (axes[3] != '\0' ||
        c.m[0][0] * (c.m[1][1] * c.m[2][2] - c.m[1][2] * c.m[2][1]) -
                c.m[0][1] * (c.m[1][0] * c.m[2][2] - c.m[1][2] * c.m[2][0]) +
                c.m[0][2] * (c.m[1][0] * c.m[2][1] - c.m[1][1] * c.m[2][0]) < TA_R(0.5)) {
        return TA_ERR_ARG;   /* more letters, or left-handed */
    }
    ta_dcm_to_euler(&c, &psi, &theta, &gamma);
    cfg->mount_deg[0] = theta / DEG + 0;   /* + 0: no -0 printed */
    cfg->mount_deg[1] = gamma / DEG + 0;
    cfg->mount_deg[2] = psi / DEG + 0;
    cfg->orientation = TA_TX_ORIENT_NOMINAL;
    return TA_OK;
}

int ta_tx_orientation(const ta_tx *f, ta_real angle[3], ta_real *sigma)
{
    ta_mat3 c;
    ta_real psi, theta, gamma;
    if (f == NULL || angle == NULL || sigma == NULL) {
        return TA_ERR_ARG;
    }
    ta_quat_to_dcm(f->orient.state == TA_TX_ORIENT_GIVEN ? f->q_start : f->orient.q, &c);
    ta_dcm_to_euler(&c, &psi, &theta, &gamma);
    angle[0] = theta;
    angle[1] = gamma;
    angle[2] = psi;
    *sigma = f->orient.state == TA_TX_ORIENT_GIVEN ? 0 : (f->orient.sigma > 0 ? f->orient.sigma : TA_PI);
    return f->orient.state;
}
