/*
 * twinalign bus layer: CAN frames of both INSs in, calibration frames out (dbc/twinalign.dbc).
 *
 * The portable core's service: decode (C code generated from the DBC by cantools), epoch
 * assembly per INS, pairing of INS2 with INS1 by time tag, the filter (twinalign.h), and the
 * output schedule. One function, ta_bus_on_frame(), takes a received frame and its receive
 * time and returns the frames to transmit, so the Linux daemon, the offline runner and an ECU
 * firmware drive the same code. C99, no heap, no OS calls, no global state, deterministic.
 *
 * Two clocks. Time tags (the INSs' own microsecond clock, carried in INSx_Time) order, pair
 * and step the filter; nothing else. Receive times (the caller's monotonic microsecond clock,
 * e.g. the kernel's receive timestamp or a capture's timestamps) drive the timeouts: epoch
 * assembly, stream alive, and the output schedule. Receive times must not go backwards (an
 * earlier one is treated as equal to the last).
 *
 * Epoch assembly. Every frame of an INS epoch carries its 8-bit epoch counter. An epoch is
 * complete when its Time, Attitude, RollVelE and VelNU frames are in, plus LatAlt and Longitude
 * when its Time frame says Pos_Valid; frames may come in any order and interleaved with the
 * next epoch's. An epoch without position takes the INS's last position advanced by its
 * velocity (the filter needs latitude and height only for the earth model); until a first
 * position has come, or once it is older than pos_max_age_us, epochs are dropped. A complete
 * epoch waits for an older, still incomplete epoch of the same INS (so epochs leave in counter
 * order), at most until that one times out. Counted and dropped: a frame of wrong length,
 * RTR or error frames and FD frames on an INS ID (wrong_layout), a repeated frame of an epoch
 * (duplicates), a signal outside its DBC range (out_of_range), an epoch still incomplete
 * epoch_timeout_us after its first frame (incomplete), an epoch with Nav_Ready, Att_Valid or
 * Vel_Valid clear (invalid), an epoch whose time tag is not after the INS's previous one
 * (late). Counter wrap is harmless: a slot lives for epoch_timeout_us, far below the 1.28 s
 * the counter takes to wrap at 200 Hz. The 48-bit time tag is unwrapped to 64 bits. A tag
 * more than 1 s behind its INS's last one is a restarted INS clock (clock_restarts): that INS's
 * time line starts anew, the pairing is emptied and the filter re-anchored (ta_rebase), so the
 * calibration carries on once both INSs tag on the same clock again.
 *
 * Pairing (twinalign/pair.h, the same module the offline runner's CSV path uses): each INS1
 * epoch gets INS2 at its time tag, exact within 1 us or interpolated on the rotation between
 * the two INS2 epochs around it when they are at most pair_max_span_us apart; INS1 epochs wait
 * (up to TA_BUS_PAIR_QUEUE of them) for INS2 to pass their time tag; those INS2 cannot bracket
 * are dropped (unpaired). A stream without a complete
 * epoch for stream_timeout_us (or three of its own epoch periods, for a stream slower than
 * that) is not alive (status bit); the filter then simply gets no epochs,
 * and resumes through its gap handling (TA_GAP) when both are back: never an interpolation
 * across the silence.
 *
 * Outputs (IDs out_base + 0..9, the DBC's 0x180..0x189 by default): every out_period_us of
 * INS time (the time tags of the epochs stepped) TA_Estimate, TA_EstimatePsi, TA_Sigma,
 * (once an epoch has been paired) TA_CompAttitude and TA_CompRoll, then TA_Timing, TA_Lever
 * and TA_LeverSigma (time offset, lever arm, their sigmas and flags), returned by the call that
 * steps the epoch reaching it: a host that falls behind sends them late, not fewer of them.
 * While no epoch steps (a stream silent) the estimate is held on the bus every out_period_us of
 * receive time. TA_Status every status_period_us of receive time, and at once when a
 * stream is lost or comes back (so the bit is on the bus within the stream timeout plus one
 * call: the daemon polls at 200 Hz). Estimate frames start with the first accepted epoch,
 * status at the first call. Each message has its own 4-bit
 * rolling counter. Values outside a signal's range are saturated before the generated pack
 * (counted in encode_clamped); a sigma that saturates reads 655.35 arcsec, "at least".
 *
 * Vendor profiles (profile[i] != TA_PROFILE_TWINALIGN). That INS's frames are the vendor's
 * (dbc/vendor/, decoded by code cantools generates from it, once the profile is attached:
 * ta_bus_attach_vendor), at the vendor's IDs plus id_offset[i]; the assembly is in src/core/bus/vendor_groups.c's comment: a group opened by its time
 * frame (SBG EKF_INFO, Xsens SampleTime, OxTS DateTime), complete with attitude (SBG and Xsens:
 * their quaternions; OxTS: HeadingPitchRoll) and velocity (position joining when it comes), its
 * validity from the vendor's last solution status (SBG STATUS_03, Xsens StatusWord, at most
 * status_max_age_us old: otherwise counted no_clock; OxTS's status is not read), its time the
 * unit's stamp carried to GPS time of week (clock[i] = TA_CLOCK_OWN; OxTS's DateTime is GPS time)
 * or the receive time of its opener (TA_CLOCK_RECEIVE; for the twinalign profile the receive
 * time of the epoch's first frame). Wrong lengths and FD/RTR frames count as wrong_layout, values
 * outside their range as out_of_range, the vendor's frames twinalign does not use as nothing.
 * ta_bus_init sets the filter's att_lsb_arcsec / vel_lsb_mps of a vendor INS to the profile's
 * resolution where they are 0 (ta_filter_config(&b->filter) is the configuration in effect).
 */
#ifndef TWINALIGN_BUS_H
#define TWINALIGN_BUS_H

#include <stddef.h>
#include <stdint.h>

#include "twinalign/pair.h"
#include "twinalign/transfer.h"
#include "twinalign/twinalign.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Frame flags. */
enum {
    TA_CAN_EXT = 1u << 0, /**< 29-bit identifier */
    TA_CAN_FD = 1u << 1,  /**< CAN FD frame */
    TA_CAN_RTR = 1u << 2, /**< remote request */
    TA_CAN_ERR = 1u << 3  /**< error frame (SocketCAN CAN_ERR_FLAG) */
};

#define TA_CAN_MAX_LEN 64 /**< CAN FD payload at most */

/** One CAN frame: what a driver or a capture line hands over. */
typedef struct {
    uint32_t id;                  /**< 11- or 29-bit identifier, without flag bits */
    uint8_t len;                  /**< payload bytes, 0..64 */
    uint8_t flags;                /**< TA_CAN_* */
    uint8_t data[TA_CAN_MAX_LEN];
} ta_can_frame;

#define TA_BUS_MSGS 6          /**< messages per INS (Time .. Longitude) */
#define TA_IMU_MSG_A 8         /**< INS2 a raw IMU (ins2_profile imu): IMU2_A at ins2_base + 8 */
#define TA_IMU_MSG_B 9         /**< IMU2_B at ins2_base + 9 */
#define TA_BUS_OUT_MSGS 10     /**< output messages (TA_Estimate .. TA_Guidance) */
#define TA_BUS_SLOTS 4         /**< epochs being assembled per INS */
#define TA_BUS_PAIR_QUEUE TA_PAIR_QUEUE /**< INS1 epochs waiting for INS2 (pair.h) */
#define TA_BUS_MAX_OUT 10      /**< frames one call returns at most */

/** What an INS speaks on the bus (bus.insN_profile). */
typedef enum {
    TA_PROFILE_TWINALIGN = 0, /**< dbc/twinalign.dbc: this header's contract (default) */
    TA_PROFILE_SBG = 1,       /**< SBG Systems, dbc/vendor/sbg.dbc (see "Vendor profiles") */
    TA_PROFILE_XSENS = 2,     /**< Xsens MTi, dbc/vendor/xsens.dbc */
    TA_PROFILE_OXTS = 3,      /**< OxTS RT / xNAV, dbc/vendor/oxts.dbc */
    TA_PROFILE_IMU = 4        /**< INS2 only: a raw IMU, dbc/twinalign.dbc IMU2_A and IMU2_B at
                                   bus.ins2_base + 8 and + 9 (transfer alignment: attach a
                                   ta_tx with ta_bus_attach_transfer) */
} ta_profile;

/** Which clock an INS's epochs are placed on (bus.insN_clock). */
typedef enum {
    TA_CLOCK_OWN = 0,    /**< the profile's time: twinalign's Time_Tag; SBG's TIME_STAMP carried
                              to GPS time by its UTC_0 frames, Xsens's SampleTime by its
                              UtcTime frames (UTC + 18 leap seconds); OxTS's DateTime, GPS time
                              to 0.01 s (exact at 100 Hz) (default) */
    TA_CLOCK_RECEIVE = 1 /**< the receive time of the frame that opens the epoch (an INS without
                              a usable time tag; the time-offset state takes up its delay) */
} ta_clock;

/** Bus configuration. Fill with ta_bus_config_default(), then change what differs. */
typedef struct {
    uint32_t ins_base[2];       /**< first ID of INS1's / INS2's six messages; 0x100, 0x110 */
    int profile[2];             /**< ta_profile of INS1 / INS2; default twinalign */
    uint32_t id_offset[2];      /**< added to every ID of that INS's profile; default 0 */
    int clock[2];               /**< ta_clock of INS1 / INS2; default own */
    uint32_t status_max_age_us; /**< a vendor's solution status is trusted this long; 2000000 */
    uint32_t out_base;          /**< first ID of the ten outputs; 0x180 */
    int extended;               /**< nonzero: all IDs are 29-bit; default 0 (11-bit) */
    uint32_t epoch_timeout_us;  /**< incomplete epoch dropped after; default 20000 */
    uint32_t stream_timeout_us; /**< stream not alive after this silence (or three of its epoch
                                     periods, if longer); default 50000 */
    uint32_t pos_max_age_us;    /**< position advanced by velocity at most this long; 1000000 */
    uint32_t pair_max_span_us;  /**< INS2 interpolated over at most this; default 20000 */
    uint32_t out_period_us;     /**< estimate outputs; default 100000 (10 Hz); 0 = never */
    uint32_t status_period_us;  /**< status output; default 1000000 (1 Hz); 0 = never */
} ta_bus_config;

/** Counters of the bus layer; they only grow (until ta_bus_init). */
typedef struct {
    uint32_t frames;           /**< frames offered */
    uint32_t foreign;          /**< frames with an ID that is none of the INSs' */
    uint32_t wrong_layout;     /**< INS frames of wrong length, FD, RTR or error frames */
    uint32_t out_of_range;     /**< INS frames with a signal outside its range */
    uint32_t duplicates;       /**< a frame an epoch already had */
    uint32_t incomplete;       /**< epochs timed out or evicted before completion */
    uint32_t invalid;          /**< epochs with validity bits clear */
    uint32_t no_position;      /**< epochs without a usable position */
    uint32_t late;             /**< epochs (transfer mode: IMU samples) not after their INS's
                                    previous one */
    uint32_t clock_restarts;   /**< time tags that went back more than 1 s */
    uint32_t epochs[2];        /**< complete epochs per INS */
    uint32_t paired;           /**< INS1 epochs paired (exact + interpolated) */
    uint32_t interpolated;     /**< of which interpolated */
    uint32_t unpaired;         /**< INS1 epochs without INS2 around them */
    uint32_t step_errors;      /**< paired epochs ta_step refused (transfer mode: IMU samples
                                    ta_tx_imu refused other than as late) */
    uint32_t encode_clamped;   /**< output values saturated to their signal's range */
    uint32_t outputs;          /**< frames returned for transmission */
    uint32_t no_clock;         /**< vendor epochs before their unit's clock was tied to GPS time
                                    (SBG: no UTC_0 yet since power-up), or without a solution
                                    status within status_max_age_us */
    uint32_t unattached;       /**< frames on the IDs of an INS whose profile's code no attach
                                    call has plugged in (ta_bus_attach_vendor,
                                    ta_bus_attach_transfer) */
} ta_bus_counters;

/** An INS epoch as assembled: unwrapped time tag and sample (pair.h). */
typedef ta_timed_sample ta_bus_epoch;

/** An epoch being assembled (internal). */
typedef struct {
    uint8_t state;             /* 0 free, 1 open, 2 complete and waiting, 3 done (holds counter) */
    uint8_t counter;
    uint8_t have;              /* bit i: message i received */
    uint8_t need;              /* bits required (known once the Time frame is in) */
    uint8_t flags;             /* validity bits of the Time frame */
    int64_t first_rx_us;
    uint64_t tag;              /* raw 48-bit time tag */
    ta_real att[3];            /* heading, pitch, roll [rad] */
    ta_real vel[3];
    ta_real lat, alt, lon;
} ta_bus_slot;

/** One INS's assembly state (internal). */
typedef struct {
    ta_bus_slot slot[TA_BUS_SLOTS];
    int have_tag;              /* a time tag has been unwrapped */
    uint64_t last_tag;         /* raw tag of the last complete epoch */
    int64_t last_t_us;         /* its unwrapped time */
    int have_pos;
    int64_t pos_t_us;          /* time of the last position (received or advanced) */
    int64_t pos_fix_t_us;      /* time of the last received position */
    ta_real pos[3];            /* lat, lon, alt at pos_t_us */
    ta_real pos_vel[3];        /* velocity at pos_t_us */
    int alive;
    int64_t last_rx_us;        /* receive time of the last complete epoch */
    int64_t period_us;         /* the intervals between complete epochs, followed (0: none) */
    /* a vendor profile's group being assembled (bus/vendor_groups.c) */
    int grp_open;
    uint16_t grp_have;         /* bit per TA_VP_* part */
    int grp_gps;               /* its time is GPS time already (not the unit's stamp) */
    int64_t grp_t_us;          /* the group's time stamp, unwrapped on the unit's clock */
    int64_t grp_rx_us;         /* receive time of the frame that opened it */
    ta_real grp_att[3], grp_vel[3], grp_pos[2], grp_alt;
    int have_status;           /* the unit's last solution status, and when it came */
    uint32_t status;
    int64_t status_rx_us;
    int have_stamp;            /* the unit's clock: its last raw stamp, unwrapped */
    uint32_t last_stamp;
    int64_t stamp_us;
    int have_map;              /* GPS time - unwrapped stamp [us] */
    int64_t map_us;
    int have_tow;              /* GPS time of week, unwrapped across weeks [us] */
    int64_t last_tow_us;
    int64_t tow_us;
} ta_bus_ins;

/** The hook's view of a filter step. */
typedef void (*ta_bus_step_hook)(void *user, const ta_filter *f, const ta_epoch *e,
                                 ta_status st);

/**
 * The whole service: treat as opaque except for `filter` (read its estimate with
 * ta_get_estimate) and `count`. 18,184 bytes in float, 29,984 in double plus the filter (x86-64,
 * TA_TIME_SHIFT wide).
 */
typedef struct {
    ta_bus_config cfg;
    ta_filter filter;
    ta_bus_ins ins[2];
    ta_pair pair;              /* INS2 brought to INS1's epochs (pair.h) */
    int have_comp;             /* an INS2 sample has been paired: comp_ins2 valid */
    ta_ins_sample comp_ins2;   /* INS2 at the last paired epoch */
    int have_rx;
    int64_t last_rx_us;
    int64_t next_out_us, next_status_us; /* receive times: estimate held, status */
    int have_out_t, out_pending;
    int have_paired;
    int64_t last_pair_rx_us;   /* receive time of the last paired epoch */
    int64_t both_alive_since_us; /* receive time since which both streams are alive */
    int64_t next_out_t_us;     /* INS time of the next estimate group */
    int have_expiry;
    int64_t expiry_us;         /* no slot times out before this receive time */
    uint8_t rolling[TA_BUS_OUT_MSGS];
    int have_status;           /* a status has gone out, with these alive bits: */
    unsigned alive_sent;
    uint32_t host_flags;       /* TA_BUS_HOST_* reported by the host until the next status */
    uint32_t worst_latency_us; /* since the last status */
    ta_epoch step;             /* scratch: the epoch being stepped (off the stack for ECUs) */
    ta_bus_epoch incoming;     /* scratch: the epoch being delivered */
    ta_bus_slot vendor_slot;   /* scratch: a vendor group as an assembled epoch */
    ta_bus_step_hook hook;
    void *hook_user;
    ta_tx *tx;                 /* transfer alignment (INS2 profile imu): the host's filter */
    const struct ta_bus_tx_plug_s *tx_plug;  /* its code, plugged in by ta_bus_attach_transfer */
    struct ta_guide_s *guide;  /* the guide (ta_bus_attach_guide): the host's */
    const struct ta_bus_guide_plug_s *guide_plug; /* its code, plugged in with it */
    const struct ta_bus_vendor_s *vendor[2]; /* a vendor INS's decoder (ta_bus_attach_vendor) */
    const struct ta_bus_groups_plug_s *groups; /* the vendor group assembly, with the first */
    struct {                   /* the IMU sample being assembled, and its time line */
        int open;              /* IMU2_A taken, waiting for IMU2_B */
        uint8_t counter;
        uint32_t t_low;
        int64_t rx_us;
        ta_real dang_xy[2];
        int have_t;
        int64_t t_us;          /* the last sample's full time tag */
        ta_imu_sample s;       /* scratch: the sample being stepped */
    } imu;
    ta_bus_counters count;
} ta_bus;

/** What the host reports for the status message (ta_bus_report). */
enum {
    TA_BUS_HOST_BUS_FAULT = 1u << 0, /**< bus error, bus-off or interface down */
    TA_BUS_HOST_OVERRUN = 1u << 1,   /**< a missed deadline or an overrun */
    TA_BUS_HOST_RESUMED = 1u << 2,   /**< the calibration was resumed from saved state
                                          (sticky: stays set until ta_bus_init); reporting it
                                          also gives the pairing the restored filter's time
                                          shift (ta_time_shift) */
    TA_BUS_HOST_TX_LOST = 1u << 3    /**< output frames could not be sent (status Tx_Lost) */
};

/**
 * Transfer alignment on the bus: with bus.ins2_profile = imu, INS2's frames are IMU2_A/IMU2_B
 * samples (dbc/twinalign.dbc: 24 bits of the time tag, increments rounded to 2e-7 rad and
 * 1e-4 m/s, their rounding carried by the sender) and INS1's epochs go to tx instead of the
 * dual-INS filter: ta_tx_init(tx, cfg) here, and every sample and record through ta_tx_imu and
 * ta_tx_master; the outputs (estimate, sigma, status, compensated attitude, timing, lever arm)
 * are tx's. A sample's full time tag is the one nearest the last sample's (or INS1's last, at
 * the start) within 2^23 us; a sample with neither is counted no_clock. b keeps the pointer:
 * tx must outlive b's use. Returns TA_OK, or TA_ERR_ARG (NULL, a configuration ta_tx_init
 * refuses, or bus.ins2_profile not imu). O(n^2) in the states.
 */
ta_status ta_bus_attach_transfer(ta_bus *b, ta_tx *tx, const ta_tx_config *cfg);

/**
 * The guide (twinalign/guide.h) on the bus: ta_guide_init(g, cfg) here; then after every epoch
 * the dual-INS filter steps, ta_guide_step(g, &b->filter, epoch), and with every TA_Status a
 * TA_Guidance frame (out_base + 9: the next manoeuvre, the predicted seconds to converge each
 * angle). Without it TA_Guidance is not sent. Not with transfer alignment (bus.ins2_profile
 * imu): TA_ERR_ARG, as for NULL or a configuration ta_guide_init refuses. b keeps the pointer:
 * g must outlive b's use. O(1).
 */
struct ta_guide_s;
struct ta_guide_config_s;
ta_status ta_bus_attach_guide(ta_bus *b, struct ta_guide_s *g, const struct ta_guide_config_s *cfg);

/**
 * A vendor profile's decoder (src/core/vendor/<name>.c and its generated codec). The bus layer
 * reaches a profile's code only through the attach call that names it, so that a firmware
 * links the profiles it attaches and no other. Each exists only where CMake's TA_PROFILES
 * compiled it in (default: all three); naming one that is not is a link error.
 */
typedef struct ta_bus_vendor_s ta_bus_vendor;
extern const ta_bus_vendor ta_vendor_sbg;   /**< TA_PROFILE_SBG */
extern const ta_bus_vendor ta_vendor_xsens; /**< TA_PROFILE_XSENS */
extern const ta_bus_vendor ta_vendor_oxts;  /**< TA_PROFILE_OXTS */

/**
 * Plug vendor profile v's decoder in for INS ins (0: INS1, 1: INS2), after ta_bus_init and
 * before its first frame. Until a decoder is attached, that INS's frames (the profile's IDs
 * plus id_offset) are counted as unattached and not decoded. Returns TA_OK, or TA_ERR_ARG
 * (NULL, ins not 0 or 1, or v not the profile bus.insN_profile names). O(1).
 */
ta_status ta_bus_attach_vendor(ta_bus *b, int ins, const ta_bus_vendor *v);

/**
 * Attach every compiled-in profile the configuration names (what the offline runner and the
 * daemon call; it links every profile of TA_PROFILES: a firmware that knows its INSs calls
 * ta_bus_attach_vendor instead). Returns TA_OK, or TA_ERR_ARG for NULL. O(1).
 */
ta_status ta_bus_attach_profiles(ta_bus *b);

/** Fill cfg with the defaults above (the DBC's IDs and cycle times). O(1). */
void ta_bus_config_default(ta_bus_config *cfg);

/**
 * Validate the configurations and start: filter fresh (ta_init), nothing assembled, no hook,
 * nothing attached (a vendor INS's frames wait for ta_bus_attach_vendor or
 * ta_bus_attach_profiles, an IMU INS2's for ta_bus_attach_transfer).
 * Returns TA_OK, or TA_ERR_ARG for a NULL pointer, a filter configuration ta_init refuses, or
 * base IDs whose six messages overlap or do not fit in 11 (29) bits, zero timeouts or spans.
 * On error b is untouched. O(n^2) in the filter's states.
 */
ta_status ta_bus_init(ta_bus *b, const ta_bus_config *cfg, const ta_config *fcfg);

/**
 * Call fn(user, &b->filter, epoch, status) after every ta_step the bus makes (offline
 * runners write their estimate rows there). NULL removes it. O(1). fn runs inside
 * ta_bus_on_frame / ta_bus_poll: its stack adds to theirs (ecu/check_lib.py cannot see
 * through the pointer), and it must not call back into b.
 */
void ta_bus_set_hook(ta_bus *b, ta_bus_step_hook fn, void *user);

/**
 * Take one received frame: decode it if it is one of the INSs', complete, pair and step what
 * it completes, expire what timed out, and fill out[0..] with the frames now due. rx_us is
 * the receive time (see the header comment). Frames that are not the INSs' are counted
 * (foreign) and otherwise ignored, so the whole bus may be fed in.
 * Returns the number of frames written to out (0..TA_BUS_MAX_OUT; out must hold that many),
 * or -1 on NULL arguments. Bounded time: O(TA_BUS_SLOTS + TA_BUS_PAIR_QUEUE) filter steps at
 * most (normally one).
 */
int ta_bus_on_frame(ta_bus *b, const ta_can_frame *frame, int64_t rx_us, ta_can_frame *out);

/**
 * Advance the receive clock without a frame (a timer tick: the daemon calls it every 5 ms):
 * expire epochs, update the stream-alive bits, fill out with the frames due. Returns as
 * ta_bus_on_frame.
 */
int ta_bus_poll(ta_bus *b, int64_t rx_us, ta_can_frame *out);

/**
 * Report host events for the next status message: flags (TA_BUS_HOST_*) are ORed in and
 * cleared when a status goes out (except RESUMED), latency_us is kept as the maximum since
 * then. O(1). NULL b is ignored.
 */
void ta_bus_report(ta_bus *b, uint32_t flags, uint32_t latency_us);

#define TA_BUS_MAX_RX_IDS 20 /**< IDs ta_bus_rx_ids writes at most */

/**
 * The IDs the bus layer reads with configuration c (each INS's profile at its base or offset),
 * for acceptance filters (SocketCAN's CAN_RAW_FILTER, a controller's hardware filters): into
 * ids, which must hold TA_BUS_MAX_RX_IDS. Returns how many, or -1 for NULL arguments. Frames of
 * other IDs are foreign to it. O(1).
 */
int ta_bus_rx_ids(const ta_bus_config *c, uint32_t ids[TA_BUS_MAX_RX_IDS]);

/** Nonzero if INS ins (0 = INS1, 1 = INS2) completed an epoch within stream_timeout_us (or three
 * of its epoch periods, if longer) of the last receive time. */
int ta_bus_alive(const ta_bus *b, int ins);

#ifdef __cplusplus
}
#endif

#endif /* TWINALIGN_BUS_H */
