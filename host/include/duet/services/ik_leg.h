/* duet/services/ik_leg.h: the registry service "duet.ik.leg/1", published by the ik plug-in.
 *
 * An analytic two-bone leg solve (hip - knee - ankle) for plug-ins that cannot link ik (the
 * stepspace plug-in plants feet with it). Look it up with
 *
 *     const duet_ik_leg_v1* leg = (const duet_ik_leg_v1*)host->get_service(host, DUET_IK_LEG_V1);
 *
 * (which loads the ik plug-in when needed) and check leg->struct_size before using members.
 *
 * Conventions (duet/motion.h): world space, Y up, centimetres. Vectors are double[3] (x, y, z);
 * rotations are unit quaternions as double[4] in the order (w, x, y, z). Plain C, no ownership:
 * the solver reads `in`, writes `out`, keeps nothing and is safe to call from several threads.
 *
 * What a solve does:
 *  1. bone lengths from the current positions (|knee - hip|, |ankle - knee|);
 *  2. the knee on the circle of the two-bone solution, in the plane of hip, target and pole;
 *     a target out of reach is replaced by the nearest reachable point on the hip -> target ray;
 *  3. hip and knee turn by the shortest rotations that carry the thigh and the shin onto the new
 *     bones (so the leg's twist follows the animation);
 *  4. the foot keeps its current WORLD orientation (a planted foot does not turn with the leg),
 *     then, if align_foot, turns by the shortest rotation that makes its up axis
 *     (foot_up_local, in the ankle joint's frame) parallel to floor_normal: the sole is flat;
 *  5. the new local rotations follow from the new world ones and parent_rotation.
 */
#ifndef DUET_SERVICES_IK_LEG_H
#define DUET_SERVICES_IK_LEG_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define DUET_IK_LEG_V1 "duet.ik.leg/1"

typedef struct duet_ik_leg_in {
    double hip[3], knee[3], ankle[3]; /* current world positions of the three joints */
    double parent_rotation[4];        /* world orientation of the hip joint's parent (the pelvis) */
    double hip_rotation[4];           /* current world orientations of hip, knee and ankle joints */
    double knee_rotation[4];
    double ankle_rotation[4];
    double target[3];                 /* where the ankle joint should go */
    int has_pole;                     /* 1: bend the knee toward `pole`; 0: keep the current bend plane
                                         (the current knee; for a straight leg, the toe direction) */
    double pole[3];                   /* a world point in front of the knee */
    int has_toe;                      /* 1: `toe` is the toe joint's world position (a straight-leg fallback) */
    double toe[3];
    int align_foot;                   /* 1: make the sole parallel to the floor (step 4) */
    double floor_normal[3];           /* usually (0, 1, 0) */
    double foot_up_local[3];          /* the foot's up axis in the ankle joint's frame; (0, 1, 0) for
                                         skeletons whose rest pose stands flat with identity rotations */
} duet_ik_leg_in;

typedef struct duet_ik_leg_out {
    double knee[3], ankle[3];         /* new world positions (ankle = target when reached) */
    double hip_local[4];              /* new local rotations, to store in the motion */
    double knee_local[4];
    double ankle_local[4];
    double hip_rotation[4];           /* the same as world orientations */
    double knee_rotation[4];
    double ankle_rotation[4];
} duet_ik_leg_out;

/* Result codes of solve(). */
enum { DUET_IK_LEG_REACHED = 0, DUET_IK_LEG_CLAMPED = 1, DUET_IK_LEG_BAD_INPUT = -1 };

typedef struct duet_ik_leg_v1 {
    uint32_t struct_size; /* sizeof(duet_ik_leg_v1) of the provider */
    /* DUET_IK_LEG_REACHED, DUET_IK_LEG_CLAMPED (target out of reach: the nearest point was used),
     * or DUET_IK_LEG_BAD_INPUT (NULL pointers, non-finite numbers, zero-length bones; `out` is then
     * left unchanged). */
    int (*solve)(const duet_ik_leg_in* in, duet_ik_leg_out* out);
    /* A static, human-readable description of the last BAD_INPUT reason for this thread. */
    const char* (*last_error)(void);
} duet_ik_leg_v1;

#ifdef __cplusplus
}
#endif

#endif /* DUET_SERVICES_IK_LEG_H */
