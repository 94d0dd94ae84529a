# SPDX-License-Identifier: GPL-3.0-or-later
# Four floors, arrows only point down: core <- io <- render <- ui (see CONVENTIONS).
subdir('core')
subdir('io')
subdir('cli')
subdir('render')
subdir('ui')
