#!/usr/bin/env bash
# Install (or remove) the tomato-edge appliance on a harvester's PC.
#
#   sudo systemd/install.sh [--arm-usb VID:PID[:SERIAL]]   install or upgrade, start
#   sudo systemd/install.sh --uninstall [--purge]          remove (--purge: config, state, user too)
#   systemd/install.sh --dry-run                           print the steps, change nothing
#   systemd/install.sh --root DIR                          write everything under DIR (tests, staging)
#
# What it does: a system user tomato-edge (groups dialout, plugdev); the package from
# this source tree in /opt/tomato-edge/venv; /etc/tomato-edge/config.yaml from
# `tomato-edge config --defaults` if there is none (an existing one is kept); the
# OpenVINO telemetry opt-out in the service's home; the unit and the udev rules; then
# daemon-reload, udev reload and `systemctl enable --now` (only `enable` where systemd
# is not running, as when an image is built). Running it again changes
# nothing: each file is written only when its content differs, and pip runs only when
# the source tree, the extras or the constraints changed.
#
# With --root DIR, every path is under DIR and nothing acts on the running system
# (useradd, chown, systemctl, udevadm are printed, not run). The venv's scripts then
# name DIR in their first line: a --root tree is for inspection, not for copying.
set -euo pipefail
# The venv and the config must be readable by the service user whatever root's umask is.
umask 022

usage() {
    cat <<'EOF'
usage: install.sh [options]
  --root DIR, --prefix DIR  write everything under DIR; run no system command (print it)
  --dry-run                 print what would be done; change nothing
  --uninstall               remove the service, the venv, the unit and the udev rules
  --purge                   with --uninstall: also /etc/tomato-edge, /var/lib/tomato-edge, the user
  --arm-usb VID:PID[:SERIAL]  the arm's USB serial adapter, for the /dev/tomato-arm rule
  --src DIR                 the source tree to install (default: this script's repository)
  --python PY               the interpreter the venv is made with (default: python3)
  --extras LIST             pip extras to install (default: appliance)
  --pip-arg ARG             one more argument for pip install (repeatable)
  --no-start                install and enable, but do not start or restart the service
  -h, --help                this text
EOF
}

NAME=tomato-edge
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
src="$(dirname "$here")"
root=""
dry_run=0
action=install
purge=0
start=1
python=python3
extras=appliance
arm_usb=""
pip_args=()

while [ $# -gt 0 ]; do
    case "$1" in
        --root|--prefix) root="${2:?$1 needs a directory}"; shift ;;
        --root=*|--prefix=*) root="${1#*=}" ;;
        --dry-run) dry_run=1 ;;
        --uninstall) action=uninstall ;;
        --purge) purge=1 ;;
        --arm-usb) arm_usb="${2:?--arm-usb needs VID:PID[:SERIAL]}"; shift ;;
        --arm-usb=*) arm_usb="${1#*=}" ;;
        --src) src="${2:?--src needs a directory}"; shift ;;
        --src=*) src="${1#*=}" ;;
        --python) python="${2:?--python needs an interpreter}"; shift ;;
        --python=*) python="${1#*=}" ;;
        --extras) extras="${2?--extras needs a list}"; shift ;;
        --extras=*) extras="${1#*=}" ;;
        --pip-arg) pip_args+=("${2:?--pip-arg needs an argument}"); shift ;;
        --pip-arg=*) pip_args+=("${1#*=}") ;;
        --no-start) start=0 ;;
        -h|--help) usage; exit 0 ;;
        *) echo "install.sh: unknown option: $1" >&2; usage >&2; exit 64 ;;
    esac
    shift
done

if [ "$purge" = 1 ] && [ "$action" != uninstall ]; then
    echo "install.sh: --purge goes with --uninstall" >&2
    exit 64
fi
if [ -n "$root" ]; then
    mkdir -p "$root"
    root="$(cd "$root" && pwd)"
fi

opt_dir="$root/opt/$NAME"
venv="$opt_dir/venv"
etc_dir="$root/etc/$NAME"
config="$etc_dir/config.yaml"
arm_env="$etc_dir/arm-usb.env"
state_dir="$root/var/lib/$NAME"
unit="$root/etc/systemd/system/$NAME.service"
rules="$root/etc/udev/rules.d/99-$NAME.rules"
stamp="$opt_dir/source.sha256"

say() { echo "install.sh: $*"; }
show() { printf 'would run:'; printf ' %q' "$@"; echo; }

# Commands on this machine's files: printed under --dry-run, run otherwise.
run() {
    if [ "$dry_run" = 1 ]; then
        show "$@"
    else
        "$@"
    fi
}

# Commands on the running system (users, ownership, systemd, udev): printed as well
# under --root, where there is no system of DIR's to act on.
sys() {
    if [ "$dry_run" = 1 ] || [ -n "$root" ]; then
        show "$@"
    else
        "$@"
    fi
}

systemd_running() { [ -z "$root" ] && [ -d /run/systemd/system ]; }

# udev re-reads its rules; a machine without udev, or with udev installed but its
# daemon not running (a container, a chroot), is told, not failed: the daemon reads
# the rules when it starts.
reload_udev() {
    if [ -z "$root" ] && [ "$dry_run" = 0 ]; then
        if ! command -v udevadm >/dev/null; then
            say "udevadm not found: udev was not told to re-read its rules (no udev here?)"
            return
        fi
        if ! udevadm control --ping >/dev/null 2>&1; then
            say "udev is not running: it was not told to re-read its rules (it reads them when it starts)"
            return
        fi
    fi
    sys udevadm control --reload
    if [ "${1:-}" = --trigger ]; then
        sys udevadm trigger --subsystem-match=usb --subsystem-match=video4linux --subsystem-match=tty
    fi
}

# Write stdin to $1 with mode $2, only when the content differs; wrote=1 when it did.
# (Steps report through globals, never through their exit status: a function called
# as a condition would run with set -e off.)
wrote=0
changed=0
put() {
    local dest="$1" mode="$2" tmp
    wrote=0
    tmp="$(mktemp)"
    cat >"$tmp"
    if [ -f "$dest" ] && cmp -s "$tmp" "$dest"; then
        say "unchanged: $dest"
    elif [ "$dry_run" = 1 ]; then
        echo "would write: $dest (mode $mode)"
        wrote=1
    else
        install -D -m "$mode" "$tmp" "$dest"
        say "wrote: $dest"
        wrote=1
    fi
    rm -f "$tmp"
}

# A fingerprint of what pip would install: the source files, the extras, the constraints.
source_fingerprint() {
    {
        (cd "$src" && find . \( -name .git -o -name .venv -o -name build -o -name dist \
                -o -name '*.egg-info' -o -name __pycache__ -o -name .pytest_cache \
                -o -name .ruff_cache -o -name .hypothesis -o -name runs \) -prune \
                -o -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum)
        echo "extras=$extras pip_args=${pip_args[*]:-}"
    } | sha256sum | cut -d' ' -f1
}

ensure_user() {
    if [ -z "$root" ] && getent passwd "$NAME" >/dev/null; then
        sys usermod --append --groups dialout,plugdev "$NAME"
        return
    fi
    local g
    for g in dialout plugdev; do
        if [ -n "$root" ] || ! getent group "$g" >/dev/null; then
            sys groupadd --system -f "$g"
        fi
    done
    sys useradd --system --user-group --groups dialout,plugdev \
        --home-dir "/var/lib/$NAME" --no-create-home --shell /usr/sbin/nologin \
        --comment "tomato-edge vision appliance" "$NAME"
}

install_venv() {
    local fingerprint spec constraints=()
    fingerprint="$(source_fingerprint)"
    if [ -x "$venv/bin/$NAME" ] && [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$fingerprint" ]; then
        say "unchanged: $venv (same source, extras and constraints)"
        return
    fi
    if [ ! -x "$venv/bin/python" ]; then
        "$python" -c 'import sys; sys.exit(sys.version_info < (3, 10))' \
            || { echo "install.sh: $python is older than Python 3.10" >&2; exit 69; }
        run "$python" -m venv "$venv"
    fi
    spec="$src"
    [ -n "$extras" ] && spec="$src[$extras]"
    [ -f "$src/constraints.txt" ] && constraints=(-c "$src/constraints.txt")
    run "$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
        ${constraints[@]+"${constraints[@]}"} ${pip_args[@]+"${pip_args[@]}"} "$spec"
    changed=1
    if [ "$dry_run" = 0 ]; then
        echo "$fingerprint" >"$stamp"
        say "installed: $venv"
    fi
}

install_config() {
    if [ -f "$config" ]; then
        say "kept: $config"
        local check
        if [ "$dry_run" = 0 ] && ! check="$("$venv/bin/$NAME" config --check "$config" 2>&1)"; then
            say "warning: $config does not validate; the service will exit 78 until it is fixed:"
            echo "$check" >&2
        fi
        return
    fi
    changed=1
    if [ "$dry_run" = 1 ]; then
        echo "would write: $config (from $NAME config --defaults, mode 0640)"
        return
    fi
    local defaults
    defaults="$("$venv/bin/$NAME" config --defaults)"
    put "$config" 0640 <<<"$defaults"
    sys chown "root:$NAME" "$config"
}

# The telemetry consent file OpenVINO reads from ~/intel ("0": declined), in the
# service's home, so that an OpenVINO which ignores OPENVINO_TELEMETRY_OPTOUT stays quiet.
install_consent() {
    put "$state_dir/intel/openvino_telemetry" 0644 <<<"0"
    if [ "$wrote" = 1 ]; then
        sys chown -R "$NAME:$NAME" "$state_dir"
    fi
}

# The udev rules with the arm's adapter filled in (from --arm-usb, else the saved env file).
render_rules() {
    local vendor="" product="" serial=""
    if [ -n "$arm_usb" ]; then
        IFS=: read -r vendor product serial <<<"$arm_usb"
    elif [ -f "$arm_env" ]; then
        vendor="$(sed -n 's/^ARM_VENDOR=//p' "$arm_env")"
        product="$(sed -n 's/^ARM_PRODUCT=//p' "$arm_env")"
        serial="$(sed -n 's/^ARM_SERIAL=//p' "$arm_env")"
    fi
    local hex='^[0-9a-fA-F]{4}$'
    if [ -n "$vendor$product" ] && ! { [[ "$vendor" =~ $hex ]] && [[ "$product" =~ $hex ]]; }; then
        echo "install.sh: --arm-usb wants VID:PID[:SERIAL] with 4-digit hex ids, got '$arm_usb'" >&2
        exit 64
    fi
    if [[ "$serial" == *[\"\\]* ]]; then
        echo "install.sh: the adapter's serial must not hold quotes or backslashes" >&2
        exit 64
    fi
    if [ -z "$vendor" ]; then
        cat "$here/99-$NAME.rules"
        return
    fi
    local rule
    if [ -n "$serial" ]; then rule="s|@ARM_SERIAL@|$serial|"; else rule='s|ATTRS{serial}=="@ARM_SERIAL@", ||'; fi
    sed -e "s|@ARM_VENDOR@|${vendor,,}|" -e "s|@ARM_PRODUCT@|${product,,}|" -e "$rule" "$here/99-$NAME.rules"
}

save_arm_env() {
    [ -n "$arm_usb" ] || return 0
    local vendor product serial
    IFS=: read -r vendor product serial <<<"$arm_usb"
    printf 'ARM_VENDOR=%s\nARM_PRODUCT=%s\nARM_SERIAL=%s\n' "${vendor,,}" "${product,,}" "$serial" \
        | put "$arm_env" 0644
}

do_install() {
    if [ -z "$root" ] && [ "$dry_run" = 0 ] && [ "$(id -u)" != 0 ]; then
        echo "install.sh: run as root (or use --root DIR / --dry-run)" >&2
        exit 77
    fi
    ensure_user
    install_venv
    install_config
    save_arm_env
    install_consent
    put "$opt_dir/README.md" 0644 <"$here/README.md"
    put "$unit" 0644 <"$here/$NAME.service"
    [ "$wrote" = 1 ] && changed=1
    local rules_text
    rules_text="$(render_rules)"
    put "$rules" 0644 <<<"$rules_text"
    if [ "$wrote" = 1 ]; then
        reload_udev --trigger
    fi
    if ! systemd_running; then
        # enable only links files, which works without a running systemd (an image
        # being built); reload and start need the manager.
        say "systemd is not running here (or --root): enabling $NAME for the next boot, not starting it"
        sys systemctl enable "$NAME"
        return
    fi
    sys systemctl daemon-reload
    if [ "$start" = 0 ]; then
        sys systemctl enable "$NAME"
    elif [ "$changed" = 1 ] && systemctl is-active --quiet "$NAME"; then
        sys systemctl enable "$NAME"
        sys systemctl restart "$NAME"
    else
        sys systemctl enable --now "$NAME"
    fi
    say "done: systemctl status $NAME; journalctl -u $NAME"
}

remove() {
    local path="$1"
    if [ -e "$path" ] || [ -L "$path" ]; then
        run rm -rf -- "$path"
        say "removed: $path"
    fi
}

do_uninstall() {
    if [ -z "$root" ] && [ "$dry_run" = 0 ] && [ "$(id -u)" != 0 ]; then
        echo "install.sh: run as root (or use --root DIR / --dry-run)" >&2
        exit 77
    fi
    if systemd_running; then
        sys systemctl disable --now "$NAME" || true
    elif [ -n "$root" ] || [ -f "$unit" ]; then
        sys systemctl disable "$NAME"
    fi
    remove "$unit"
    remove "$rules"
    remove "$opt_dir"
    if [ -n "$root" ] || systemd_running; then
        sys systemctl daemon-reload
    fi
    reload_udev
    if [ "$purge" = 1 ]; then
        remove "$etc_dir"
        remove "$state_dir"
        if [ -n "$root" ] || getent passwd "$NAME" >/dev/null; then
            sys userdel "$NAME"
        fi
    else
        say "kept: $etc_dir and $state_dir (--purge removes them and the user)"
    fi
}

if [ "$action" = install ]; then do_install; else do_uninstall; fi
