# SPDX-License-Identifier: MIT
# landloc as a crazyflie-firmware out-of-tree app:
#   make CRAZYFLIE_BASE=/path/to/crazyflie-firmware          (from this folder or with make -C)
#   make CRAZYFLIE_BASE=/path/to/crazyflie-firmware cload    (flash over Crazyradio, cfloader)
# LANDLOC_ESTIMATOR=stock (default): ranges go to the firmware's EKF (estimatorEnqueueDistance).
# LANDLOC_ESTIMATOR=oot: core's EKF as an out-of-tree estimator -- a placeholder, core's EKF does
# not exist yet, so this stops with an error.

LANDLOC_CF_DIR := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
LANDLOC_ROOT := $(abspath $(LANDLOC_CF_DIR)/../..)

ifeq ($(CRAZYFLIE_BASE),)
$(error Set CRAZYFLIE_BASE to a crazyflie-firmware checkout (with its submodules), e.g. make CRAZYFLIE_BASE=$$HOME/crazyflie-firmware)
endif

LANDLOC_ESTIMATOR ?= stock
ifeq ($(LANDLOC_ESTIMATOR),oot)
$(error LANDLOC_ESTIMATOR=oot: core's EKF (core/estimation/ekf) does not exist yet; only the stock EKF can be used today)
else ifneq ($(LANDLOC_ESTIMATOR),stock)
$(error LANDLOC_ESTIMATOR must be stock or oot)
endif

# The firmware looks for Kbuild files in OOT (oot.mk defaults it to $(PWD), which make -C does not change).
OOT := $(LANDLOC_CF_DIR)
OOT_CONFIG := $(LANDLOC_CF_DIR)/app-config
OOT_USES_CXX := 1
EXTRA_CFLAGS += -I$(LANDLOC_ROOT) -I$(LANDLOC_CF_DIR) -I$(LANDLOC_CF_DIR)/src

include $(CRAZYFLIE_BASE)/tools/make/oot.mk
