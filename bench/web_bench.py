#!/usr/bin/python3
"""The web page's figures (a benchmark, not a test): its transfer size (each file gzipped, as a
server would send it), the time from navigation to the first frame in headless Chromium, and
the frame time of the 14,400-triangle ellipsoid stage in the page beside the native
BM_RenderFrame* on the same machine.
Usage: /usr/bin/python3 bench/web_bench.py [build/release/bench/lightlab_bench]"""
import gzip
import json
import os
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'tests', 'web'))
from webpage import ROOT, WEB, Browser  # noqa: E402


def main():
    bench = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, 'build', 'release', 'bench', 'lightlab_bench')
    total = 0
    print('transfer size (gzip -9 of each file):')
    for name in sorted(os.listdir(WEB)):
        with open(os.path.join(WEB, name), 'rb') as f:
            data = f.read()
        packed = len(gzip.compress(data, 9))
        total += packed
        print('  %-14s %8d bytes, %8d gzipped' % (name, len(data), packed))
    print('  %-14s %8s        %8d gzipped (%.2f MB)' % ('all', '', total, total / 1e6))

    browser = Browser(1024, 768)
    try:
        firsts = []
        for _ in range(5):
            browser.open('width=800&height=600')
            firsts.append(browser.driver.execute_script('return window.lightlabFirstFrame'))
        print('navigation to the first frame (800 x 600 cube): %.0f ms the first time (nothing cached), then %s ms; '
              'median %.0f ms' % (firsts[0], ', '.join('%.0f' % t for t in firsts[1:]), statistics.median(firsts)))
        page = {}
        # BM_RenderFrame's scene: the diffuse stage's light on the 120 x 60 ellipsoid (14,400 triangles).
        for name, query in (('BM_RenderFrame', 'object=ellipsoid&stacks=120&slices=60&width=800&height=600'),
                            ('BM_RenderFrameSpecular', 'object=ellipsoid&stacks=120&slices=60&specular=0.5&width=800&height=600')):
            browser.open(query)
            browser.driver.execute_script('window.lightlab.benchmark(10)')  # warm
            runs = [browser.driver.execute_script('return window.lightlab.benchmark(60)') for _ in range(3)]
            page[name] = min(runs)
            print('page  %-26s %.2f ms a frame (min of 3 runs of 60 frames: %s)'
                  % (name, page[name], ', '.join('%.2f' % r for r in runs)))
    finally:
        browser.close()
    if os.path.exists(bench):
        out = os.path.join(os.path.dirname(WEB), 'web-bench-native.json')
        subprocess.run([bench, '--benchmark_filter=^BM_RenderFrame(Specular)?/', '--benchmark_out=' + out,
                        '--benchmark_out_format=json', '--benchmark_repetitions=3'], capture_output=True, check=True)
        with open(out) as f:
            results = json.load(f)['benchmarks']
        runs = {}
        for b in results:
            if b.get('run_type') == 'iteration':
                runs.setdefault(b['run_name'].split('/')[0], []).append(b['real_time'] if b['time_unit'] == 'ms' else b['real_time'] / 1e6)
        for name, times in runs.items():
            print('native %-25s %.2f ms a frame (min of %d; the page takes %.1f times as long)'
                  % (name, min(times), len(times), page.get(name, 0) / min(times)))
    else:
        print('no native benchmark at %s: cmake --build --preset release builds it' % bench)


if __name__ == '__main__':
    main()
