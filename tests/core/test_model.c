/*
 * The models against finite differences: F of the error dynamics against a nonlinear INS
 * error propagation, both attitude Jacobians against the exact residual, the paper's
 * corrected Eqs. 17-19, interpolation, and the specific force.
 * The references are computed in double whatever the build's scalar type.
 */
#include "test_util.h"

#include <string.h>

#include "math/earth.h"
#include "filter/model.h"

typedef double m3[3][3];
static const double DEG = 3.14159265358979323846 / 180.0;
static const double OMEGA = 7.292115e-5, A = 6378137.0, E2 = 6.69437999014132e-3;

static void d_euler(double psi, double th, double ga, m3 c)
{
    ta_mat3 r;
    int i, j;
    ta_euler_to_dcm(TA_R(psi), TA_R(th), TA_R(ga), &r);
    /* recompute in double from the same formula (the core may be float) */
    {
        const double sp = sin(psi), cp = cos(psi), st = sin(th), ct = cos(th), sg = sin(ga), cg = cos(ga);
        const double r1[3] = {cg, 0, sg}, r2[3] = {st * sg, ct, -st * cg};
        for (j = 0; j < 3; ++j) {
            c[0][j] = cp * r1[j] - sp * r2[j];
            c[1][j] = sp * r1[j] + cp * r2[j];
        }
        c[2][0] = -ct * sg;
        c[2][1] = st;
        c[2][2] = ct * cg;
    }
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            assert_close(r.m[i][j], c[i][j], 4 * TA_TEST_TOL);
        }
    }
}

static void mul(m3 a, m3 b, m3 c)
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
}

static void transpose(m3 a, m3 t)
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            t[i][j] = a[j][i];
        }
    }
}

static void expm(const double p[3], m3 c)
{
    const double a2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2], a = sqrt(a2);
    const double s = a < 1e-12 ? 1.0 : sin(a) / a, k = a < 1e-12 ? 0.5 : (1 - cos(a)) / a2;
    const double K[3][3] = {{0, -p[2], p[1]}, {p[2], 0, -p[0]}, {-p[1], p[0], 0}};
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            c[i][j] = (i == j) + s * K[i][j] + k * (p[i] * p[j] - (i == j) * a2);
        }
    }
}

static void logm(m3 c, double p[3])
{
    const double v[3] = {0.5 * (c[2][1] - c[1][2]), 0.5 * (c[0][2] - c[2][0]), 0.5 * (c[1][0] - c[0][1])};
    const double s = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double a = atan2(s, 0.5 * (c[0][0] + c[1][1] + c[2][2] - 1));
    const double f = s < 1e-15 ? 1.0 : a / s;
    int i;
    for (i = 0; i < 3; ++i) {
        p[i] = v[i] * f;
    }
}

static void radii(double lat, double *rm, double *rn)
{
    const double w = 1 - E2 * sin(lat) * sin(lat);
    *rn = A / sqrt(w);
    *rm = *rn * (1 - E2) / w;
}

/* Navigation rate of an INS at (lat, h, v) with attitude C, specific force f_n (in its own
 * computed frame) and transport: v' and the frame rate w_in. */
static void nav_rates(double lat, double h, const double v[3], const double f_n[3], double vdot[3],
                      double w_in[3], double *latdot, double *londot)
{
    double rm, rn, a[3], g;
    const double sl = sin(lat), cl = cos(lat);
    radii(lat, &rm, &rn);
    w_in[0] = -v[1] / (rm + h);
    w_in[1] = OMEGA * cl + v[0] / (rn + h);
    w_in[2] = OMEGA * sl + v[0] * sl / cl / (rn + h);
    a[0] = w_in[0];
    a[1] = w_in[1] + OMEGA * cl;
    a[2] = w_in[2] + OMEGA * sl;
    g = (double)ta_gravity(TA_R(lat), TA_R(h));
    vdot[0] = f_n[0] - (a[1] * v[2] - a[2] * v[1]);
    vdot[1] = f_n[1] - (a[2] * v[0] - a[0] * v[2]);
    vdot[2] = f_n[2] - (a[0] * v[1] - a[1] * v[0]) - g;
    *latdot = v[1] / (rm + h);
    *londot = v[0] / ((rn + h) * cl);
}

typedef struct {
    double lat, h, v[3], f_n[3], w_ib[3];
    m3 c1;
} nominal;

/*
 * Nonlinear rate of the error state x (INS2 relative to INS1): INS2's computed frame is
 * C2' = exp(-[phi x]) C1, its velocity v1 + dV (dV_U = 0), its position (lat + dlat,
 * lon + dlon), its gyro and accelerometer err by eps and nab in b1.
 */
static void error_rate(nominal *n, const double x[TA_NX], double xdot[TA_NX])
{
    double v2[3], fb[3], f2b[3], f2n[3], vd1[3], vd2[3], w1[3], w2[3], lat1d, lon1d, lat2d, lon2d;
    double e[3][3], mphi[3], c1t[3][3], om[3][3], ce[3];
    const double lat2 = n->lat + x[TA_X_DLAT];
    int i, k;
    m3 c2;
    memset(xdot, 0, sizeof(double) * TA_NX);
    for (i = 0; i < 3; ++i) {
        v2[i] = n->v[i] + (i < 2 ? x[TA_X_VE + i] : 0.0);
        mphi[i] = -x[TA_X_PHI_E + i];
    }
    expm(mphi, e);
    mul(e, n->c1, c2);
    transpose(n->c1, c1t);
    for (i = 0; i < 3; ++i) {
        fb[i] = c1t[i][0] * n->f_n[0] + c1t[i][1] * n->f_n[1] + c1t[i][2] * n->f_n[2];
        f2b[i] = fb[i] + x[TA_X_NAB_X + i];
    }
    for (i = 0; i < 3; ++i) {
        f2n[i] = c2[i][0] * f2b[0] + c2[i][1] * f2b[1] + c2[i][2] * f2b[2];
    }
    nav_rates(n->lat, n->h, n->v, n->f_n, vd1, w1, &lat1d, &lon1d);
    nav_rates(lat2, n->h, v2, f2n, vd2, w2, &lat2d, &lon2d);
    xdot[TA_X_VE] = vd2[0] - vd1[0];
    xdot[TA_X_VN] = vd2[1] - vd1[1];
    xdot[TA_X_DLAT] = lat2d - lat1d;
    xdot[TA_X_DLON] = lon2d - lon1d;
    /* E = C2' C1^T = exp(-[phi x]); E' = E [(C1 eps) x] - [w2 x] E + E [w1 x] */
    for (i = 0; i < 3; ++i) {
        ce[i] = n->c1[i][0] * x[TA_X_EPS_X] + n->c1[i][1] * x[TA_X_EPS_Y] + n->c1[i][2] * x[TA_X_EPS_Z];
    }
    {
        double W1[3][3] = {{0, -w1[2], w1[1]}, {w1[2], 0, -w1[0]}, {-w1[1], w1[0], 0}};
        double W2[3][3] = {{0, -w2[2], w2[1]}, {w2[2], 0, -w2[0]}, {-w2[1], w2[0], 0}};
        double CE[3][3] = {{0, -ce[2], ce[1]}, {ce[2], 0, -ce[0]}, {-ce[1], ce[0], 0}};
        double edot[3][3], a1[3][3], a2[3][3], a3[3][3], et[3][3], omv[3], pp[3], pm[3], ep[3][3], em[3][3], r[3][3];
        const double dt = 1e-3;
        mul(e, CE, a1);
        mul(W2, e, a2);
        mul(e, W1, a3);
        for (i = 0; i < 3; ++i) {
            for (k = 0; k < 3; ++k) {
                edot[i][k] = a1[i][k] - a2[i][k] + a3[i][k];
            }
        }
        transpose(e, et);
        mul(edot, et, om);               /* skew: E' E^T */
        omv[0] = 0.5 * (om[2][1] - om[1][2]);
        omv[1] = 0.5 * (om[0][2] - om[2][0]);
        omv[2] = 0.5 * (om[1][0] - om[0][1]);
        for (i = 0; i < 3; ++i) {
            pp[i] = omv[i] * dt;
            pm[i] = -omv[i] * dt;
        }
        expm(pp, ep);
        mul(ep, e, r);
        logm(r, pp);
        expm(pm, em);
        mul(em, e, r);
        logm(r, pm);
        for (i = 0; i < 3; ++i) {
            xdot[TA_X_PHI_E + i] = -(pp[i] - pm[i]) / (2 * dt);
        }
    }
}

static void check_F(nominal *n)
{
    ta_nav nav;
    static ta_sparse F;
    static ta_real rows[TA_NY][TA_NX], fd[TA_NX][TA_NX];
    double x[TA_NX], gp[TA_NX], gm[TA_NX];
    /* perturbation sizes: small against the nonlinearity, large against round-off */
    const double step[TA_NX] = {1e-3, 1e-3, 1e-6, 1e-6, 1e-6, 1e-8, 1e-8, 1e-7, 1e-7, 1e-7,
                                1e-4, 1e-4, 1e-4, 1e-6, 1e-6, 1e-6};
    int i, j;
    nav.lat = TA_R(n->lat);
    nav.alt = TA_R(n->h);
    for (i = 0; i < 3; ++i) {
        nav.vel[i] = TA_R(n->v[i]);
        nav.f_n[i] = TA_R(n->f_n[i]);
        for (j = 0; j < 3; ++j) {
            nav.c_b1n.m[i][j] = TA_R(n->c1[i][j]);
        }
    }
    ta_error_dynamics(&nav, rows, &F);
    assert_true(F.n <= TA_F_MAX);
    for (i = 0; i < F.n; ++i) {
        assert_true(F.row[i] < TA_NY);   /* the static tail has no dynamics */
    }
    ta_sparse_to_dense(&F, fd);
    for (i = 0; i < TA_NY; ++i) {           /* the dense rows and the list agree */
        for (j = 0; j < TA_NX; ++j) {
            assert_true(fd[i][j] == rows[i][j]);
        }
    }
    for (j = 0; j < TA_NX; ++j) {
        double colmax = 0;
        memset(x, 0, sizeof x);
        x[j] = step[j];
        error_rate(n, x, gp);
        x[j] = -step[j];
        error_rate(n, x, gm);
        for (i = 0; i < TA_NX; ++i) {
            const double num = (gp[i] - gm[i]) / (2 * step[j]);
            colmax = fabs(num) > colmax ? fabs(num) : colmax;
        }
        for (i = 0; i < TA_NX; ++i) {
            const double num = (gp[i] - gm[i]) / (2 * step[j]);
            /* F is the exact first-order expansion (curvature radii included), so what is
             * left is the perturbation's second-order term and float round-off */
            const double tol = (sizeof(ta_real) == 4 ? 1e-4 : 1e-6) * (fabs(num) + colmax) + 1e-16;
            if (fabs((double)fd[i][j] - num) > tol) {
                print_error("F[%d][%d] = %.6e, finite difference %.6e\n", i, j, (double)fd[i][j], num);
                fail();
            }
        }
    }
}

static void test_F_against_nonlinear_propagation(void **state)
{
    nominal n;
    (void)state;
    memset(&n, 0, sizeof n);
    /* moving, turning, accelerating, banked; then standing still */
    n.lat = 39.98 * DEG;
    n.h = 50;
    n.v[0] = 15.0;
    n.v[1] = -8.0;
    n.v[2] = 0.5;
    n.f_n[0] = 0.8;
    n.f_n[1] = -0.3;
    n.f_n[2] = 9.9;
    d_euler(-120 * DEG, 3 * DEG, -2 * DEG, n.c1);
    check_F(&n);
    memset(n.v, 0, sizeof n.v);
    n.f_n[0] = n.f_n[1] = 0;
    n.f_n[2] = 9.8;
    n.lat = -33 * DEG;
    d_euler(0.3, 0, 0, n.c1);
    check_F(&n);
}

/* The attitude residual model: r(dphi, mu) about phi_hat = 0 against H = [-J, J C1]. */
static void residual_at(ta_model model, m3 c1, m3 chat, const double dphi[3],
                        const double mu[3], double r_out[3], ta_real jac[3][3])
{
    m3 e, m, c2, a;
    ta_mat3 tc1, tc2, tch, eye;
    ta_real r[3];
    const ta_real zero[3] = {0, 0, 0};
    double mphi[3];
    int i, j;
    for (i = 0; i < 3; ++i) {
        mphi[i] = -dphi[i];
    }
    expm(mphi, e);
    expm(mu, m);
    mul(e, c1, a);
    mul(a, m, c2);
    mul(c2, chat, a);     /* C2 = exp(-[dphi x]) C1 exp([mu x]) C_hat */
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            tc1.m[i][j] = TA_R(c1[i][j]);
            tc2.m[i][j] = TA_R(a[i][j]);
            tch.m[i][j] = TA_R(chat[i][j]);
        }
    }
    ta_rotvec_to_dcm(zero, &eye);      /* exp(-[phi_hat x]) with phi_hat = 0 */
    assert_int_equal(ta_attitude_residual(model, 0, &tc1, &tc2, &eye, &tch, r, jac), 0);
    for (i = 0; i < 3; ++i) {
        r_out[i] = (double)r[i];
    }
}

static void check_jacobian(ta_model model, double psi, double th, double ga, double tol)
{
    m3 c1, chat;
    ta_real jac[3][3], j0[3][3];
    double r0[3], rp[3], rm[3], z[3] = {0, 0, 0};
    const double h = sizeof(ta_real) == 4 ? 1e-3 : 1e-6;
    int k, i, a;
    d_euler(psi, th, ga, c1);
    d_euler(0.1 * DEG, 0.2 * DEG, -0.15 * DEG, chat);
    residual_at(model, c1, chat, z, z, r0, j0);
    for (i = 0; i < 3; ++i) {
        assert_close(r0[i], 0.0, 10 * TA_TEST_TOL);
    }
    for (k = 0; k < 6; ++k) {
        double dp[3] = {0, 0, 0}, mu[3] = {0, 0, 0};
        double *v = k < 3 ? dp : mu;
        v[k % 3] = h;
        residual_at(model, c1, chat, dp, mu, rp, jac);
        v[k % 3] = -h;
        residual_at(model, c1, chat, dp, mu, rm, jac);
        for (i = 0; i < 3; ++i) {
            /* H = [-J | J C1] */
            double hij;
            if (k < 3) {
                hij = -(double)j0[i][k];
            } else {
                hij = 0;
                for (a = 0; a < 3; ++a) {
                    hij += (double)j0[i][a] * c1[a][k - 3];
                }
            }
            assert_close((rp[i] - rm[i]) / (2 * h), hij, tol * (1 + fabs(hij)));
        }
    }
}

static void test_attitude_jacobians(void **state)
{
    const double att[][3] = {{0, 0, 0},        {-45 * DEG, 0, 0},       {-135 * DEG, 30 * DEG, 20 * DEG},
                             {2.0, -12 * DEG, -35 * DEG}, {-0.7, 80 * DEG, 5 * DEG}};
    const double tol = sizeof(ta_real) == 4 ? 2e-3 : 1e-7;
    size_t i;
    (void)state;
    for (i = 0; i < sizeof att / sizeof att[0]; ++i) {
        check_jacobian(TA_MODEL_DCM, att[i][0], att[i][1], att[i][2], tol);
        /* the Euler model's residual curves fast near pitch 80: looser there */
        check_jacobian(TA_MODEL_PAPER, att[i][0], att[i][1], att[i][2], i == 4 ? 50 * tol : tol);
    }
}

/* Eqs. 17-19 of the paper with the corrections of conventions.md, at C_hat = I, phi = 0. */
static void test_paper_equations_corrected(void **state)
{
    const double att[][3] = {{-45 * DEG, 0, 0}, {-135 * DEG, 30 * DEG, 20 * DEG}, {-1.1, -20 * DEG, 40 * DEG}};
    size_t c;
    (void)state;
    for (c = 0; c < sizeof att / sizeof att[0]; ++c) {
        m3 s;
        ta_mat3 p;
        ta_real j[3][3];
        double Hphi[3][3], Hmu[3][3];
        int a, b, k;
        d_euler(att[c][0], att[c][1], att[c][2], s);
        for (a = 0; a < 3; ++a) {
            for (b = 0; b < 3; ++b) {
                p.m[a][b] = TA_R(s[a][b]);
            }
        }
        assert_int_equal(ta_euler_jacobian(&p, j), 0);
        for (a = 0; a < 3; ++a) {
            for (b = 0; b < 3; ++b) {
                Hphi[a][b] = -(double)j[a][b];
                Hmu[a][b] = 0;
                for (k = 0; k < 3; ++k) {
                    Hmu[a][b] += (double)j[a][k] * s[k][b];
                }
            }
        }
        {
            const double S11 = s[0][0], S12 = s[0][1], S13 = s[0][2], S21 = s[1][0], S22 = s[1][1];
            const double S23 = s[1][2], S31 = s[2][0], S32 = s[2][1], S33 = s[2][2];
            const double ct = sqrt(1 - S32 * S32), dg = S31 * S31 + S33 * S33, dp = S12 * S12 + S22 * S22;
            const double tol = 20 * TA_TEST_TOL;
            /* Eq. 17: pitch difference */
            assert_close(Hphi[0][0], -S22 / ct, tol);
            assert_close(Hphi[0][1], S12 / ct, tol);
            assert_close(Hmu[0][0], S33 / ct, tol);
            assert_close(Hmu[0][2], -S31 / ct, tol);
            assert_close(Hmu[0][1], 0.0, tol);
            /* Eq. 18: roll difference; the dtheta coefficient's sign is corrected */
            assert_close(Hphi[1][0], (S21 * S33 - S23 * S31) / dg, tol);
            assert_close(Hphi[1][1], (S13 * S31 - S11 * S33) / dg, tol);
            assert_close(Hmu[1][0], -S32 * S31 / dg, tol);
            assert_close(Hmu[1][1], 1.0, tol);
            assert_close(Hmu[1][2], -S32 * S33 / dg, tol);
            /* Eq. 19: yaw (= -heading) difference; dpsi numerator S11 S22 - S12 S21 */
            assert_close(Hphi[2][2], -1.0, tol);
            assert_close(Hphi[2][1], S32 * S22 / dp, tol);
            assert_close(Hphi[2][0], S12 * S32 / dp, tol);
            assert_close(Hmu[2][0], -(S13 * S22 - S23 * S12) / dp, tol);
            assert_close(Hmu[2][2], (S11 * S22 - S12 * S21) / dp, tol);
        }
    }
}

static void test_paper_model_singular_at_vertical(void **state)
{
    ta_mat3 p;
    ta_real j[3][3];
    (void)state;
    ta_euler_to_dcm(TA_R(0.3), TA_R(3.14159265358979323846 / 2), 0, &p);
    assert_int_equal(ta_euler_jacobian(&p, j), -1);
}

static void test_interpolation_exact(void **state)
{
    ta_ins_sample a, b, m;
    ta_mat3 ca, cm, cb, d;
    ta_real phi[3], half[3], r[3];
    int i;
    (void)state;
    memset(&a, 0, sizeof a);
    a.lat = TA_R(0.7);
    a.lon = TA_R(3.1);
    a.alt = 10;
    a.vel[0] = 1;
    a.vel[1] = 2;
    a.roll = TA_R(0.05);
    a.pitch = TA_R(0.1);
    a.heading = TA_R(6.2);    /* across north */
    b = a;
    b.lat = TA_R(0.7001);
    b.lon = TA_R(-3.1);       /* across the antimeridian */
    b.vel[0] = 3;
    b.roll = TA_R(0.07);
    b.pitch = TA_R(0.08);
    b.heading = TA_R(0.2);
    assert_int_equal(ta_sample_interpolate(&a, &b, TA_R(0.25), &m), TA_OK);
    assert_close(m.vel[0], 1.5, TA_TEST_TOL);
    assert_close(m.lat, 0.700025, 4 * TA_TEST_TOL);
    assert_true(fabs((double)m.lon) > 3.1);   /* stayed on the short way round */
    /* attitude: C_a^T C_m is a quarter of the rotation C_a^T C_b */
    ta_euler_to_dcm(-a.heading, a.pitch, a.roll, &ca);
    ta_euler_to_dcm(-b.heading, b.pitch, b.roll, &cb);
    ta_euler_to_dcm(-m.heading, m.pitch, m.roll, &cm);
    ta_mat3_tmul(&ca, &cb, &d);
    ta_dcm_to_rotvec(&d, phi);
    ta_mat3_tmul(&ca, &cm, &d);
    ta_dcm_to_rotvec(&d, half);
    for (i = 0; i < 3; ++i) {
        r[i] = phi[i] * TA_R(0.25);
        assert_close(half[i], r[i], 20 * TA_TEST_TOL);
    }
    assert_int_equal(ta_sample_interpolate(&a, &b, TA_R(1.5), &m), TA_ERR_ARG);
    assert_int_equal(ta_sample_interpolate(NULL, &b, TA_R(0.5), &m), TA_ERR_ARG);
}

static void test_specific_force(void **state)
{
    const ta_real v0[3] = {0, 0, 0};
    const ta_real vn[3] = {0, 20, 0}, vn2[3] = {0, TA_R(20.01), 0};
    ta_real f[3];
    const double lat = 0.7;
    (void)state;
    /* standing still: f = (0, 0, g) */
    ta_specific_force(TA_R(lat), 0, v0, v0, TA_R(0.005), f);
    assert_close(f[0], 0.0, 1e-12);
    assert_close(f[2], (double)ta_gravity(TA_R(lat), 0), 1e-6);
    /* northward, accelerating at 2 m/s^2: Coriolis pushes east-west, f_N = 2 */
    ta_specific_force(TA_R(lat), 0, vn, vn2, TA_R(0.005), f);
    assert_close(f[1], 2.0, sizeof(ta_real) == 4 ? 2e-3 : 1e-9);
    assert_close(f[0], -2 * 7.292115e-5 * sin(lat) * 20.005, 1e-6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_F_against_nonlinear_propagation),
        cmocka_unit_test(test_attitude_jacobians),
        cmocka_unit_test(test_paper_equations_corrected),
        cmocka_unit_test(test_paper_model_singular_at_vertical),
        cmocka_unit_test(test_interpolation_exact),
        cmocka_unit_test(test_specific_force),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
