# Shared by scripts/demo and scripts/test: create .venv and install scaleplan into it, unless it is current.
# "Current" means an earlier install from the same pyproject.toml, with at least the extras asked for, left its
# stamp in .venv (the install is editable, so changes to the sources need no reinstall).

stamp_of() {  # the stamp an install with extras "$1" leaves
  printf '%s %s %s\n' "$(sha256sum pyproject.toml | cut -d' ' -f1)" "$(python3 --version 2>&1)" "$1"
}

ensure_venv() {  # ensure_venv EXTRAS   ("" or "dev")
  local extras="$1" spec="."
  [ -n "$extras" ] && spec=".[$extras]"
  if [ -x .venv/bin/scaleplan ] && [ -f .venv/scaleplan-stamp ] \
     && { grep -qxF "$(stamp_of "$extras")" .venv/scaleplan-stamp || { [ -z "$extras" ] \
          && grep -qxF "$(stamp_of dev)" .venv/scaleplan-stamp; }; }; then
    return 0
  fi
  python3 -m venv .venv
  .venv/bin/python -m pip install --quiet --upgrade pip
  .venv/bin/python -m pip install --quiet -e "$spec"
  stamp_of "$extras" >> .venv/scaleplan-stamp
}
