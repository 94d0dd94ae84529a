# SPDX-License-Identifier: GPL-3.0-or-later
# gettext: the broome-pot and broome-update-po targets, and the .mo files for LINGUAS.
i18n.gettext(gettext_package, preset: 'glib')
