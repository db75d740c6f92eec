#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# ctest entry (label mcu): cross-compiles the Crazyflie port and core/uwb with the firmware's
# flags against cf_api/firmware_api.h (CI has no firmware tree), links them into one relocatable
# object, and checks that
#   - every source is listed in the Kbuild files and every core/uwb source has a wrapper;
#   - the object's unresolved symbols are exactly the functions and variables firmware_api.h
#     declares (plus compiler runtime), so the header neither misses nor over-declares anything;
#   - nothing needs the heap, exceptions, RTTI, guarded statics or a global constructor
#     (.init_array: the Crazyflie's startup code runs none).
# Exit 77 (ctest: skipped) with a notice when the cross compiler is missing.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-$root/build/crazyflie-port}
for tool in arm-none-eabi-g++ arm-none-eabi-gcc arm-none-eabi-ld arm-none-eabi-nm arm-none-eabi-objdump; do
  if ! command -v "$tool" >/dev/null; then
    echo "NOTICE: $tool not found: the Crazyflie port cross-build check is SKIPPED (run scripts/setup.sh)"
    exit 77
  fi
done
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$out" && mkdir -p "$out/obj"

# 1. Kbuild lists exactly the sources of each folder; core/uwb sources all have a wrapper.
for dir in src src/core src/c; do
  listed=$(sed -n 's/^obj-y *+= *//p' "$here/$dir/Kbuild" | tr ' ' '\n' | sed -n 's/\.o$//p' | sort)
  present=$(find "$here/$dir" -maxdepth 1 \( -name "*.cpp" -o -name "*.c" \) -printf "%f\n" | sed "s/\.[^.]*$//" | sort)
  [[ "$listed" == "$present" ]] || fail "$dir/Kbuild lists {$(echo $listed)} but the folder has {$(echo $present)}"
done
while IFS= read -r src; do
  rel=${src#"$root/core/uwb/"}
  wrapper="$here/src/core/uwb_${rel//\//_}"
  grep -qx "#include \"core/uwb/$rel\"" "$wrapper" 2>/dev/null || fail "core/uwb/$rel has no wrapper ${wrapper#"$here/"}"
done < <(find "$root/core/uwb" -name '*.cpp' | sort)
for wrapper in "$here"/src/core/*.cpp; do
  inc=$(sed -n 's/^#include "\(.*\)"$/\1/p' "$wrapper")
  [[ -f "$root/$inc" ]] || fail "${wrapper#"$here/"} includes $inc, which no longer exists"
done

# 2. Compile with the firmware's flags (tools/kbuild/Makefile.kbuild, Makefile, src/Kbuild).
arch=(-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -fno-math-errno -D__FPU_PRESENT=1)
common=("${arch[@]}" -Os -Werror -Wall -Wmissing-braces -Wdouble-promotion -fno-exceptions -fno-strict-aliasing
        -ffunction-sections -fdata-sections -D__firmware__ -DCRAZYFLIE_FW -DLANDLOC_CF_API_ONLY
        -I"$root" -I"$here" -I"$here/src")
n=0
while IFS= read -r src; do
  obj="$out/obj/$(echo "${src#"$here/"}" | tr '/' '_').o"
  case "$src" in
    *.cpp) arm-none-eabi-g++ "${common[@]}" -std=gnu++17 -fno-rtti -fno-threadsafe-statics -c "$src" -o "$obj" ;;
    *.c) arm-none-eabi-gcc "${common[@]}" -std=gnu11 -c "$src" -o "$obj" ;;
  esac
  n=$((n + 1))
done < <(find "$here/src" -name '*.cpp' -o -name '*.c' | sort)
# The firmware build re-declares the prototypes after the real headers (src/c/api_check.c); here
# the same sequence runs over the header's own types, so that section stays valid C.
printf '#include "cf_api/firmware_api.h"\n#define LANDLOC_CF_API_PROTOTYPES_ONLY\n#undef LANDLOC_CF_FIRMWARE_API_H\n#include "cf_api/firmware_api.h"\n' \
  > "$out/redeclare.c"
arm-none-eabi-gcc "${common[@]}" -std=gnu11 -c "$out/redeclare.c" -o "$out/redeclare.o"

# 3. One relocatable object; unresolved symbols are the firmware API.
arm-none-eabi-ld -r -o "$out/landloc_cf.o" "$out"/obj/*.o
undefined=$(arm-none-eabi-nm -u "$out/landloc_cf.o" | awk '{print $2}' | sort -u)
defined=$(arm-none-eabi-nm --defined-only "$out/landloc_cf.o" | awk '{print $3}' | sort -u)
runtime='^(memcpy|memset|memmove|memcmp|__aeabi_[a-z0-9_]+|__cxa_pure_virtual)$'
forbidden='^(malloc|free|calloc|realloc|_Znwj|_Znaj|_ZdlPv|_ZdaPv|_ZdlPvj|__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|__gxx_personality_v0|_Unwind_Resume|__cxa_guard_acquire|__cxa_atexit|__dynamic_cast|_ZTI.*)$'
bad=$( (echo "$undefined"; echo "$defined") | grep -E "$forbidden" || true)
[[ -z "$bad" ]] || fail "heap, exceptions, RTTI or guarded statics referenced: $(echo $bad)"
if arm-none-eabi-objdump -h "$out/landloc_cf.o" | grep -Eq '\.(init_array|ctors|preinit_array)'; then
  fail "a global constructor is needed (.init_array); the Crazyflie never runs it"
fi
api=$(sed -n '/---- functions and variables/,$p' "$here/cf_api/firmware_api.h" | grep -E '^[A-Za-z].*\);$|^extern [^"]*;$' |
      sed -E 's/^extern [^;]*[ *]([A-Za-z_][A-Za-z0-9_]*);$/\1/; s/^[^(]*[ *]([A-Za-z_][A-Za-z0-9_]*)\(.*$/\1/' | sort -u)
expected=$(comm -23 <(echo "$api") <(echo "$defined"))
firmware_used=$(echo "$undefined" | grep -Ev "$runtime" || true)
missing=$(comm -13 <(echo "$expected") <(echo "$firmware_used"))
unused=$(comm -23 <(echo "$expected") <(echo "$firmware_used"))
[[ -z "$missing" ]] || fail "the port references symbols firmware_api.h does not declare: $(echo $missing)"
[[ -z "$unused" ]] || fail "firmware_api.h declares what the port does not use: $(echo $unused)"
echo "Crazyflie port: $n sources cross-compiled; firmware symbols used ($(echo "$firmware_used" | wc -l)):"
echo "$firmware_used" | sed 's/^/  /'
echo "Defined by the port for the firmware: $(comm -12 <(echo "$api") <(echo "$defined") | tr '\n' ' ')"
arm-none-eabi-size -t "$out"/obj/*.o | tail -n 1 | awk '{print "text " $1 " B, data " $2 " B, bss " $3 " B (port + core/uwb, before --gc-sections)"}'
