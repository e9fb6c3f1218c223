project('bubbles', 'cpp', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0.0',
  default_options : [
    'cpp_std=c++20',
    'warning_level=3',
    'buildtype=release',
    'b_ndebug=if-release',
  ])

cxx = meson.get_compiler('cpp')
add_project_arguments(cxx.get_supported_arguments([
  '-Wshadow', '-Wnon-virtual-dtor', '-Wold-style-cast', '-Wcast-align', '-Wunused',
  '-Woverloaded-virtual', '-Wnull-dereference', '-Wdouble-promotion', '-Wformat=2',
  '-Wimplicit-fallthrough',
]), language : 'cpp')

# `make fuzz`: everything instrumented for libFuzzer's coverage, the targets linked with it.
if get_option('fuzz')
  if cxx.get_id() != 'clang'
    error('-Dfuzz=true needs clang (CC=clang CXX=clang++)')
  endif
  add_project_arguments('-fsanitize=fuzzer-no-link', language : ['c', 'cpp'])
endif

eigen_dep = dependency('eigen3', version : '>= 3.3', include_type : 'system')
json_dep = dependency('nlohmann_json', version : '>= 3.9', include_type : 'system')
cairo_dep = dependency('cairo', include_type : 'system')
gtest_dep = dependency('gtest', main : true, include_type : 'system')
thread_dep = dependency('threads')

project_include = include_directories('.', 'protocols')

subdir('warp')
subdir('sensing')
subdir('protocols')
subdir('compositor')
subdir('clients')
subdir('bench')
subdir('tests')
subdir('fuzz')

scdoc = find_program('scdoc', required : false)
if scdoc.found()
  foreach page : ['warp-tool.1', 'bubbles.1', 'bubbles.5', 'bubblectl.1', 'bubble-vnc.1',
                 'bubble-clock.1', 'bubble-agenda.1', 'bubbles-sense.1']
    custom_target(page,
      input : 'docs/man/' + page + '.scd',
      output : page,
      command : [scdoc],
      feed : true,
      capture : true,
      install : true,
      install_dir : get_option('mandir') / 'man' + page.split('.')[-1])
  endforeach
endif
