# SPDX-License-Identifier: GPL-3.0-or-later
project('broome', 'c',
  version: '0.1.0',
  license: 'GPL-3.0-or-later',
  meson_version: '>= 1.0',
  default_options: ['c_std=gnu11', 'warning_level=2', 'buildtype=debugoptimized'],
)

app_id = 'io.github.broome.Broome'
gettext_package = meson.project_name()
cc = meson.get_compiler('c')

prefix = get_option('prefix')
localedir = prefix / get_option('localedir')
libexecdir = prefix / get_option('libexecdir')
datadir = prefix / get_option('datadir')

add_project_arguments(
  '-DGLIB_VERSION_MIN_REQUIRED=GLIB_VERSION_2_74',
  '-DGLIB_VERSION_MAX_ALLOWED=GLIB_VERSION_2_74',
  '-DGDK_VERSION_MIN_REQUIRED=GDK_VERSION_3_24',
  '-DGDK_VERSION_MAX_ALLOWED=GDK_VERSION_3_24',
  '-DG_LOG_USE_STRUCTURED',
  cc.get_supported_arguments([
    '-Wno-unused-parameter',
    '-Wno-missing-field-initializers',
    '-Wshadow',
    '-Wstrict-prototypes',
    '-Wmissing-prototypes',
    '-Wformat=2',
    '-Wimplicit-fallthrough',
    '-Werror=implicit-function-declaration',
  ]),
  language: 'c',
)

conf = configuration_data()
conf.set_quoted('APPLICATION_ID', app_id)
conf.set_quoted('PACKAGE_VERSION', meson.project_version())
conf.set_quoted('GETTEXT_PACKAGE', gettext_package)
conf.set_quoted('LOCALEDIR', localedir)
conf.set_quoted('LIBEXECDIR', libexecdir)
conf.set10('BROOME_FAULT_INJECTION', get_option('fault_injection'))
configure_file(output: 'config.h', configuration: conf)
config_inc = include_directories('.')

libm = cc.find_library('m', required: false)
glib_dep = dependency('glib-2.0', version: '>= 2.74')
gio_dep = dependency('gio-2.0', version: '>= 2.74')
cjson_dep = dependency('libcjson')
epoxy_dep = dependency('epoxy')
gtk_dep = dependency('gtk+-3.0', version: '>= 3.24')
gnome = import('gnome')
i18n = import('i18n')

subdir('data')
subdir('ui')
subdir('src')
subdir('po')
subdir('tests')
