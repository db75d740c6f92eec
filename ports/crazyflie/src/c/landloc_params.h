/* SPDX-License-Identifier: MIT
 * The app's Crazyflie parameters (group "landloc"), shared by the C file that registers them and
 * the C++ code that reads them. Written by the firmware's parameter task, read by the Loco deck
 * task and the app task; every field is at most 4 bytes and aligned, so each access is atomic. */
#ifndef LANDLOC_CF_PARAMS_H
#define LANDLOC_CF_PARAMS_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  uint8_t role;       /* 0 tag (mission-drone: answers, feeds the estimator), 1 anchor (polls) */
  uint8_t id;         /* USL node id (0..254; 255 is broadcast) */
  uint8_t firstPeer;  /* an anchor polls firstPeer .. firstPeer + peers - 1 */
  uint8_t peers;      /* number of peers an anchor polls (the MD count); 0: never polls */
  uint8_t method;     /* 0 SS-TWR, 1 DS-TWR 3-way, 2 DS-TWR 4-way */
  uint8_t fly;        /* 0 -> 1: take off, go to (x, y), land; 1 -> 0 in flight: land now */
  uint16_t periodMs;  /* between two polls of an anchor */
  uint16_t antDelay;  /* antenna delay in DW1000 ticks, applied to TX and RX */
  float x;            /* an anchor's position, sent in its polls; the flight's target (x, y) */
  float y;
  float z;
  float stdDev;       /* range standard deviation given to the estimator (m) */
  float height;       /* flight height (m) */
  float flyTime;      /* duration of the go-to (s) */
} landloc_params_t;

extern landloc_params_t landlocParams;

#ifdef __cplusplus
}
#endif

#endif /* LANDLOC_CF_PARAMS_H */
