"""The web page in a real browser, for the tests and the benchmark: a server on 127.0.0.1 and
headless Chromium (Debian's, with its chromedriver, through selenium), each started here and
stopped by its process id; PNG decoding; the native binary's pictures and probes to compare with.
Run with Debian's python3 (/usr/bin/python3), where python3-selenium is."""
import base64
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
import zlib

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WEB = os.path.join(ROOT, 'build', 'web')


def decode_png(data):
    """(width, height, rows): rows[y][x] is an (r, g, b) tuple; 8-bit RGB, RGBA, grey or grey+alpha."""
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise ValueError('not a PNG')
    pos, idat, width = 8, b'', 0
    while pos < len(data):
        length = int.from_bytes(data[pos:pos + 4], 'big')
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b'IHDR':
            width, height = int.from_bytes(body[0:4], 'big'), int.from_bytes(body[4:8], 'big')
            depth, colour, interlace = body[8], body[9], body[12]
            if depth != 8 or interlace != 0 or colour not in (0, 2, 4, 6):
                raise ValueError('PNG kind not read here: depth %d, colour type %d, interlace %d' % (depth, colour, interlace))
            channels = {0: 1, 2: 3, 4: 2, 6: 4}[colour]
        elif kind == b'IDAT':
            idat += body
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous, at = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + ((left + up) >> 1)) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        previous = line
        if channels >= 3:
            rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        else:
            rows.append([(line[x * channels],) * 3 for x in range(width)])
    return width, height, rows


def query_arguments(query):
    """The command-line arguments a query stands for, as the page reads it (app::queryArguments)."""
    from urllib.parse import parse_qsl
    flags = {'two-sided', 'no-axes', 'show-normals'}
    args = []
    for name, value in parse_qsl(query.lstrip('?'), keep_blank_values=True):
        if name in flags:
            args.append('--%s=%s' % (name, {'1': 'true', '0': 'false'}.get(value, value)))
        else:
            args += ['--' + name, value]
    return args


class Native:
    """The native lightlab: its render and its probe, the references the page is held to."""

    def __init__(self, binary):
        self.binary = binary
        self.dir = tempfile.mkdtemp(prefix='lightlab-web-')

    def render(self, args):
        path = os.path.join(self.dir, 'native.png')
        subprocess.run([self.binary, 'render', *args, '-o', path], check=True, capture_output=True)
        with open(path, 'rb') as f:
            return decode_png(f.read())

    def probe(self, args, x, y):
        """The probe's text, or None where the ray misses the object."""
        out = subprocess.run([self.binary, 'probe', *args, '--at', '%d,%d' % (x, y)], check=True,
                             capture_output=True, text=True).stdout
        return None if 'misses the object' in out else out

    def message(self, args):
        """The one-line message `lightlab render ARGS` gives for a bad input, without "lightlab: "."""
        r = subprocess.run([self.binary, 'render', *args, '-o', os.path.join(self.dir, 'bad.png')],
                           capture_output=True, text=True, cwd=self.dir)
        if r.returncode != 2:
            return None
        return r.stderr.strip().removeprefix('lightlab: ')


def reference_of(probe_text):
    for line in probe_text.splitlines():
        if line.strip().startswith('reference, 8-bit'):
            return tuple(int(v) for v in line.split('(')[1].split(')')[0].split(','))
    raise ValueError('no reference in the probe: ' + probe_text)


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def kill(pid):
    try:
        os.kill(pid, signal.SIGTERM)
    except ProcessLookupError:
        return
    for _ in range(50):
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return
        time.sleep(0.1)
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


class Browser:
    """build/web served on 127.0.0.1, and headless Chromium on it (WebGL 2 on SwiftShader)."""

    def __init__(self, width=1100, height=900, language='en-US'):
        if not os.path.exists(os.path.join(WEB, 'lightlab.wasm')):
            sys.exit('no web page in %s: bash scripts/web.sh --build-only builds it' % WEB)
        self.port = free_port()
        self.server = subprocess.Popen([sys.executable, '-m', 'http.server', str(self.port), '--bind', '127.0.0.1',
                                        '--directory', WEB], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(100):
            try:
                socket.create_connection(('127.0.0.1', self.port), timeout=0.2).close()
                break
            except OSError:
                time.sleep(0.05)
        options = webdriver.ChromeOptions()
        options.binary_location = '/usr/bin/chromium'
        for a in ('--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
                  '--window-size=%d,%d' % (width, height), '--disable-gpu-vsync', '--lang=' + language):
            options.add_argument(a)
        options.add_experimental_option('prefs', {'intl.accept_languages': language})  # navigator.languages
        options.set_capability('goog:loggingPrefs', {'browser': 'ALL'})
        self.service = Service('/usr/bin/chromedriver')
        try:
            self.driver = webdriver.Chrome(service=self.service, options=options)
        except Exception:
            kill(self.server.pid)
            raise
        self.driver.execute_cdp_cmd('Emulation.setDeviceMetricsOverride',
                                    {'width': width, 'height': height, 'deviceScaleFactor': 1, 'mobile': False})

    def close(self):
        driver_pid = self.service.process.pid if self.service.process else None
        browsers = []
        if driver_pid:  # the browser's processes: the driver's children
            r = subprocess.run(['pgrep', '-P', str(driver_pid)], capture_output=True, text=True)
            browsers = [int(p) for p in r.stdout.split()]
        try:
            self.driver.quit()
        except Exception:
            pass
        for pid in browsers + ([driver_pid] if driver_pid else []):
            kill(pid)
        kill(self.server.pid)
        self.server.wait()

    def url(self, query):
        return 'http://127.0.0.1:%d/?%s' % (self.port, query.lstrip('?'))

    def open(self, query):
        """Navigates to the page with this query; returns when its first frame is drawn."""
        self.driver.get(self.url(query))
        return self.wait_frames(1)

    def frames(self):
        return self.driver.execute_script('return window.lightlabFrames || 0')

    def wait_frames(self, at_least, timeout=30):
        end = time.time() + timeout
        while time.time() < end:
            if self.driver.execute_script('return !!(window.lightlab && window.lightlab.ready)') and self.frames() >= at_least:
                return self.frames()
            time.sleep(0.02)
        raise AssertionError('the page drew no frame %d in %d s (messages: %r, log: %r)'
                             % (at_least, timeout, self.messages(), self.log()))

    def settle(self):
        """Waits until the frame the last event asked for is drawn."""
        self.driver.execute_script('return new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))')

    def picture(self):
        url = self.driver.execute_script('return window.lightlab.picturePNG()')
        return decode_png(base64.b64decode(url.split(',', 1)[1]))

    def messages(self):
        return self.driver.execute_script(
            "return [...document.querySelectorAll('#messages div')].map(d => d.textContent)")

    def query(self):
        return self.driver.execute_script('return location.search').lstrip('?')

    def log(self):
        try:
            return [e['message'] for e in self.driver.get_log('browser') if 'favicon' not in e['message']]
        except Exception:
            return []


def edge_mask(rows, width, height, radius=1, step=3):
    """Pixels away from edges: every pixel within `radius` differs from this one by at most `step`
    per channel in the native picture (edges, facets and ornament boundaries are left out)."""
    keep = [[True] * width for _ in range(height)]
    for y in range(height):
        row = rows[y]
        for x in range(width):
            c = row[x]
            ok = True
            for yy in range(max(0, y - radius), min(height, y + radius + 1)):
                r2 = rows[yy]
                for xx in range(max(0, x - radius), min(width, x + radius + 1)):
                    d = r2[xx]
                    if abs(d[0] - c[0]) > step or abs(d[1] - c[1]) > step or abs(d[2] - c[2]) > step:
                        ok = False
                        break
                if not ok:
                    break
            keep[y][x] = ok
    return keep


def compare(page, native, tolerance=3):
    """(pixels compared, pixels left out as edges, the worst difference among those compared,
    where it is)."""
    w, h, a = page
    w2, h2, b = native
    if (w, h) != (w2, h2):
        raise AssertionError('the page drew %dx%d, the native render %dx%d' % (w, h, w2, h2))
    keep = edge_mask(b, w, h)
    compared = left = worst = 0
    where = None
    for y in range(h):
        for x in range(w):
            if not keep[y][x]:
                left += 1
                continue
            compared += 1
            d = max(abs(a[y][x][i] - b[y][x][i]) for i in range(3))
            if d > worst:
                worst, where = d, (x, y, a[y][x], b[y][x])
    return compared, left, worst, where
