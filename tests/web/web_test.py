#!/usr/bin/python3
"""The web page (build/web) in headless Chromium, held to the native program:
  - random states of the cube loaded from their addresses: pixels away from edges within 3/255 of
    the CPU reference (`lightlab probe`);
  - every stage (the sheet's four, a pisanka, and the lighting model's), the whole picture within
    3/255 of `lightlab render` of the same state away from edges and ornament boundaries;
  - keys and the mouse in the page: the state in the address, and its picture, equal the native
    render of that state; Ctrl+click prints what `lightlab probe` prints;
  - every bad input of the command line's tests (tests/cli/bad-input.json) that is a query
    parameter gives the command line's message on the page, the rest of the state still loaded;
  - a scene file picked in the page, and the page's scene file read by the native program.
Usage: /usr/bin/python3 tests/web/web_test.py PATH/TO/lightlab"""
import json
import os
import random
import sys
import tempfile
import time
from urllib.parse import quote

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from webpage import ROOT, Browser, Native, compare, edge_mask, query_arguments, reference_of  # noqa: E402

from selenium.webdriver.common.action_chains import ActionChains  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402

passed = failed = 0


def check(ok, what):
    global passed, failed
    if ok:
        passed += 1
        print('ok: ' + what, flush=True)
    else:
        failed += 1
        print('FAIL: ' + what, flush=True)


def triple(r, lo, hi, digits=2):
    return ','.join(str(round(r.uniform(lo, hi), digits)) for _ in range(3))


def random_cube_query(r):
    q = {'object': 'cube', 'width': '400', 'height': '300',
         'stage': r.choice(['diffuse', 'diffuse', 'ambient', 'specular', 'point', 'spot']),
         'rotate-x': str(r.randint(-180, 180)), 'rotate-y': str(r.randint(-180, 180)),
         'ambient': str(round(r.uniform(0, 1), 2)), 'light-color': triple(r, 0.3, 1),
         'object-color': triple(r, 0.1, 1)}
    if q['stage'] in ('diffuse', 'ambient', 'specular'):
        q['light-dir'] = triple(r, -1, 1)
    if q['stage'] != 'ambient':
        q['specular'] = str(round(r.uniform(0, 1), 2))
        q['shininess'] = str(r.choice([4, 16, 32, 100]))
        q['specular-model'] = r.choice(['phong', 'blinn-phong'])
        if r.random() < 0.3:
            q['shading'] = 'vertex'
    if q['stage'] in ('point', 'spot'):
        q['light-pos'] = '%s,%s,%s' % (round(r.uniform(-3, 3), 1), round(r.uniform(1.5, 4), 1), round(r.uniform(-3, 3), 1))
        q['attenuation'] = '1,%s,%s' % (round(r.uniform(0, 0.3), 2), round(r.uniform(0, 0.1), 3))
    if q['stage'] == 'spot':
        q['spot-dir'] = '0,-1,0'
        q['spot-angles'] = '%d,%d' % (r.randint(10, 25), r.randint(28, 45))
    if r.random() < 0.3:
        q['gamma'] = str(round(r.uniform(1, 2.6), 1))
    if r.random() < 0.3:
        q['two-sided'] = '1'
    if r.random() < 0.5:
        q['eye'] = '%s,%s,%s' % (round(r.uniform(3, 6), 1), round(r.uniform(1, 5), 1), round(r.uniform(2, 6), 1))
    if r.random() < 0.3:
        q['background'] = triple(r, 0, 1)
    q['no-axes'] = '1'
    return '&'.join('%s=%s' % (k, v) for k, v in q.items())


def random_states(browser, native):
    r = random.Random(20261215)
    probes = states = 0
    worst = 0
    for n in range(30):
        query = random_cube_query(r)
        args = query_arguments(query)
        browser.open(query)
        errors = browser.messages()
        if errors:
            check(False, 'state %d loaded without messages: %s' % (n, errors))
            continue
        w, h, page = browser.picture()
        _, _, ref_rows = native.render(args)
        keep = edge_mask(ref_rows, w, h, radius=2, step=4)
        background = ref_rows[0][0]
        candidates = [(x, y) for y in range(4, h - 4, 3) for x in range(4, w - 4, 3)
                      if keep[y][x] and ref_rows[y][x] != background]
        r.shuffle(candidates)
        taken = 0
        for x, y in candidates[:12]:
            text = native.probe(args, x, y)
            if text is None:
                continue
            ref = reference_of(text)
            got = page[y][x]
            d = max(abs(got[i] - ref[i]) for i in range(3))
            worst = max(worst, d)
            probes += 1
            taken += 1
            if d > 3:
                check(False, 'state %d (%s): pixel (%d, %d) is %s, the reference %s' % (n, query, x, y, got, ref))
            if taken == 5:
                break
        states += taken > 0
    check(states >= 28 and probes >= 120,
          '%d random cube states from their addresses: %d probes away from edges, worst %d/255 from the CPU reference '
          '(%d states probed)' % (30, probes, worst, states))


STAGES = [
    'stage=ambient', 'stage=diffuse', 'stage=ellipsoid', 'stage=pisanka',
    'stage=pisanka&pattern=hutsul&egg-preset=hen', 'stage=specular', 'stage=point', 'stage=spot', 'stage=lights',
    'stage=specular&shading=vertex&gamma=2.2', 'stage=ellipsoid&normals=smooth&two-sided=1',
    'stage=pisanka&samples=4&ornament-edges=sharp', 'stage=diffuse&background=transparent',
    'stage=diffuse&mistake=eye-space', 'stage=ellipsoid&normals=smooth&slices=6&mistake=no-renormalize',
    'stage=specular&shininess=4&mistake=reflect-sign', 'stage=specular&mistake=radians',
    'stage=material', 'stage=material&material=jade&emission=0.1,0,0.2', 'stage=texture',
    'stage=texture&texture=checker&texture-filter=nearest&texture-repeat=3,2&gamma=2.2',
    'stage=diffuse&texture=grid&specular-map=checker&specular=0.8&texture-wrap=mirror&texture-repeat=1.5,1.5',
]


def whole_pictures(browser, native):
    for stage in STAGES:
        query = stage + '&rotate-x=20&rotate-y=30&width=480&height=360'
        browser.open(query)
        compared, left, worst, where = compare(browser.picture(), native.render(query_arguments(query)))
        total = compared + left
        check(worst <= 3 and left < 0.12 * total,
              '%s: %d of %d pixels compared (the rest edges and ornament boundaries), worst %d/255%s'
              % (stage, compared, total, worst, '' if worst <= 3 else ' at %s' % (where,)))


def keys_and_mouse(browser, native):
    browser.open('width=640&height=480')
    canvas = browser.driver.find_element(By.ID, 'canvas')
    chain = ActionChains(browser.driver)
    chain.move_to_element(canvas).click().perform()  # the keyboard to the canvas
    for key in (Keys.F2, Keys.F2, Keys.F2, Keys.ARROW_UP, Keys.ARROW_UP, Keys.ARROW_RIGHT):
        ActionChains(browser.driver).send_keys(key).perform()
    browser.settle()
    query = browser.query()
    check('ambient=0.8' in query and 'rotate-x=10' in query and 'rotate-y=5' in query,
          'F2 three times, Up twice, Right: the address says %s' % query)
    # A left drag orbits the eye, a right drag turns the object, the wheel moves the eye, 3 is the ellipsoid.
    ActionChains(browser.driver).move_to_element_with_offset(canvas, 0, 0).click_and_hold() \
        .move_by_offset(60, 0).move_by_offset(0, -30).release().perform()
    for key in ('3', 'n', 'g', 'm', Keys.F4):  # the ellipsoid, smooth normals, gamma 2.2, Blinn-Phong, k_s 0.1
        ActionChains(browser.driver).send_keys(key).perform()
    browser.driver.execute_script("""
        const c = document.getElementById('canvas');
        c.dispatchEvent(new PointerEvent('pointerdown', {button: 2, clientX: 300, clientY: 200, bubbles: true, pointerId: 7}));
        c.dispatchEvent(new PointerEvent('pointermove', {button: 2, clientX: 340, clientY: 180, bubbles: true, pointerId: 7}));
        c.dispatchEvent(new PointerEvent('pointerup', {button: 2, clientX: 340, clientY: 180, bubbles: true, pointerId: 7}));
        c.dispatchEvent(new WheelEvent('wheel', {deltaY: 100, bubbles: true, cancelable: true}));""")
    browser.settle()
    query = browser.query()
    check(all(part in query.split('&') for part in ('stage=ellipsoid', 'normals=smooth', 'gamma=2.2',
                                                      'specular-model=blinn-phong', 'specular=0.1'))
          and 'eye=' in query and 'rotate-x=20' in query,
          'a left drag, 3, N, G, M, F4, a right drag and the wheel: the address says %s' % query)
    compared, left, worst, where = compare(browser.picture(), native.render(query_arguments(query)))
    check(worst <= 3, 'the picture after the keys and the mouse is lightlab render of the address (%d pixels compared, '
                      'worst %d/255%s)' % (compared, worst, '' if worst <= 3 else ' at %s' % (where,)))
    # Ctrl+click: the probe's text, as `lightlab probe --at X,Y` prints it for the address's state.
    ActionChains(browser.driver).key_down(Keys.CONTROL).move_to_element_with_offset(canvas, 0, 0).click() \
        .key_up(Keys.CONTROL).perform()
    browser.settle()
    shown = browser.driver.execute_script("return document.getElementById('probe').textContent")
    x, y = 320, 240
    expected = native.probe(query_arguments(browser.query()), x, y) or ''
    strip = lambda t: [l for l in t.splitlines() if not l.strip().startswith('rendered')]  # noqa: E731
    check(shown != '' and strip(shown) == strip(expected),
          'Ctrl+click at (%d, %d) shows what lightlab probe prints (%d lines)' % (x, y, len(shown.splitlines())))
    # Ctrl+click on the background removes it.
    ActionChains(browser.driver).key_down(Keys.CONTROL).move_to_element_with_offset(canvas, -310, -230).click() \
        .key_up(Keys.CONTROL).perform()
    browser.settle()
    check(browser.driver.execute_script("return document.getElementById('probe').hidden"),
          'Ctrl+click on the background removes the probe')


def bad_inputs(browser, native):
    with open(os.path.join(ROOT, 'tests', 'cli', 'bad-input.json')) as f:
        cases = json.load(f)
    browser.open('width=320&height=240')
    not_parameters = {'--scene', '--save-scene', '--scene-out', '--panel', '--ui-scale', '-o', '--at', '--scale',
                      '--turntable', '--fps', '--show-vectors', '--json', '--fovy', '--tolerance', '--real-size',
                      '--gizmos', '--compare'}  # the command line's own: the address refuses them in words of its own
    tried = wrong = 0
    for case in cases:
        args = case['args']
        if args[0] in ('render', 'view', 'probe', 'export'):
            args = args[1:]
        if '-o' in args:
            i = args.index('-o')
            args = args[:i] + args[i + 2:]
        if not args or any(a in not_parameters for a in args) or not args[0].startswith('--'):
            continue
        items, i = [], 0
        while i < len(args):
            name = args[i][2:]
            value = args[i + 1] if i + 1 < len(args) and not args[i + 1].startswith('--') else None
            items.append(name if value is None else name + '=' + quote(value, safe=',:;'))
            i += 1 if value is None else 2
        # The message of the command line for what the address stands for (a NAME without a
        # value is NAME with an empty one).
        expected = native.message(query_arguments('&'.join(items)))
        if expected is None:
            continue
        search = 'width=320&height=240&' + '&'.join(items)  # the case's items last: the last of a name counts
        browser.driver.execute_script('window.lightlab.open(arguments[0])', search)
        shown = browser.messages()
        width = browser.driver.execute_script("return document.getElementById('canvas').width")
        tried += 1
        # A refused width of its own replaces the 320 before it: the default's 800 stays.
        want = 800 if any(item.split('=')[0] == 'width' for item in items) else 320
        if expected not in shown or width != want:
            wrong += 1
            check(False, '?%s shows %r, the command line says %r (canvas %d wide, %d expected)'
                  % (search, shown, expected, width, want))
    check(tried >= 55 and wrong == 0,
          '%d of the command line\'s %d bad inputs are query parameters (the rest are files, -o, the window\'s and '
          'the probe\'s options): each shows the command line\'s message on the page, and the rest of the address '
          'still loads' % (tried, len(cases)))


def scene_files(browser, native):
    work = tempfile.mkdtemp(prefix='lightlab-web-scene-')
    scene = os.path.join(work, 'mine.toml')
    native_args = ['--stage', 'spot', '--rotate-x', '25', '--width', '400', '--height', '300']
    import subprocess
    subprocess.run([native.binary, 'render', *native_args, '-o', os.path.join(work, 'x.png'), '--save-scene', scene],
                   check=True, stdout=subprocess.DEVNULL)
    browser.open('width=320&height=240')
    picker = browser.driver.find_element(By.ID, 'scene-file')
    browser.driver.execute_script('arguments[0].hidden = false', picker)
    picker.send_keys(scene)
    for _ in range(100):
        if 'stage=spot' in browser.query():
            break
        time.sleep(0.05)
    browser.settle()
    compared, left, worst, where = compare(browser.picture(), native.render(native_args))
    check('stage=spot' in browser.query() and worst <= 3,
          'a scene file picked in the page draws what lightlab render --scene draws (worst %d/255)' % worst)
    # The page's own scene file, read by the native program, draws the page's picture.
    text = browser.driver.execute_script("return Module.ccall('ll_scene', 'string', [], [])")
    mine = os.path.join(work, 'from-page.toml')
    with open(mine, 'w') as f:
        f.write(text)
    compared, left, worst, where = compare(browser.picture(), native.render(['--scene', mine]))
    check(worst <= 3, 'the page\'s scene file, read by lightlab render --scene, draws the page\'s picture')
    # A bad scene file: the command line's message (its path aside).
    bad = os.path.join(work, 'bad.toml')
    with open(bad, 'w') as f:
        f.write('stage = "spot"\nambient = 70\n')
    picker.send_keys(bad)
    time.sleep(0.3)
    expected = native.message(['--scene', bad]).replace(bad, '/upload/bad.toml')
    check(expected in browser.messages(), 'a bad scene file gives the command line\'s message: %r' % expected)


def panel_edits(browser, native):
    # The panel's edits change the state itself (not a reparse of the address): each is the picture
    # the command line draws with the same options, a bad value the command line's message, the
    # state left as it was.
    base = 'stage=specular&rotate-x=20&rotate-y=30&width=480&height=360'
    browser.open(base)
    for name, value in (('shininess', '16'), ('light-color', '1,0.8,0.6'), ('object', 'ellipsoid'), ('gamma', '2.2')):
        browser.driver.execute_script('window.lightlab.set(arguments[0], arguments[1])', name, value)
        browser.settle()
        base_args = query_arguments(base)
        args = base_args + ['--%s' % name, value]
        check(not browser.messages(), 'the panel sets %s=%s without a message' % (name, value))
        base = base + '&%s=%s' % (name, value)
        compared, left, worst, where = compare(browser.picture(), native.render(query_arguments(base)))
        check(worst <= 3, 'after the panel sets %s=%s the page draws what lightlab render %s draws (worst %d/255)'
              % (name, value, ' '.join(args), worst))
    for name, value in (('ambient', '20'), ('stage', 'pisnka'), ('spot-dir', '0,-1,0')):
        browser.driver.execute_script('window.lightlab.set(arguments[0], arguments[1])', name, value)
        expected = native.message(['--%s' % name, value])
        check(expected in browser.messages(), 'the panel refuses %s=%s with the command line\'s message %r (shown: %r)'
              % (name, value, expected, browser.messages()))
    browser.driver.execute_script("window.lightlab.setLights(['type:point;position:0,3,0', 'type:spot'])")
    expected = native.message(['--light', 'type:point;position:0,3,0', '--light', 'type:spot'])
    check(expected in browser.messages(), 'the panel refuses a bad light with the command line\'s message %r' % expected)
    compared, left, worst, where = compare(browser.picture(), native.render(query_arguments(base)))
    check(worst <= 3, 'after the refused edits the picture is the one before them (worst %d/255)' % worst)


def own_images(browser, native):
    """An image of one's own dropped on the picture and picked with Open image: the page's picture is
    what lightlab render --texture FILE draws, and the address leaves the image out."""
    import base64
    import numpy as np
    from PIL import Image
    work = tempfile.mkdtemp(prefix='lightlab-web-image-')
    texels = np.random.default_rng(5).integers(0, 256, (7, 9, 3), dtype=np.uint8)
    path = os.path.join(work, 'mine.png')
    Image.fromarray(texels).save(path)
    query = 'stage=diffuse&rotate-x=20&rotate-y=30&texture-filter=nearest&width=400&height=300'
    browser.open(query)
    data = base64.b64encode(open(path, 'rb').read()).decode()
    browser.driver.execute_script(
        "const bytes = Uint8Array.from(atob(arguments[0]), (c) => c.charCodeAt(0));"
        "const dt = new DataTransfer();"
        "dt.items.add(new File([bytes], 'mine.png', {type: 'image/png'}));"
        "document.getElementById('canvas').dispatchEvent(new DragEvent('drop', {dataTransfer: dt, bubbles: true}));",
        data)
    time.sleep(0.5)
    browser.settle()
    compared, left, worst, where = compare(browser.picture(), native.render(query_arguments(query) + ['--texture', path]))
    check(worst <= 3 and 'texture=' not in browser.query().replace('-texture=', ''),
          'an image dropped on the picture is its diffuse map, as lightlab render --texture draws it (worst %d/255), '
          'and stays out of the address (%s)' % (worst, browser.query()))
    # Picked with Open image: a file that is not an image is refused in the command line's words.
    bad = os.path.join(work, 'notes.png')
    with open(bad, 'w') as f:
        f.write('not a picture')
    picker = browser.driver.find_element(By.ID, 'image-file')
    browser.driver.execute_script('arguments[0].hidden = false', picker)
    picker.send_keys(bad)
    time.sleep(0.5)
    check(any("--texture cannot read 'notes.png': it is neither a PNG nor a JPEG file" in m for m in browser.messages()),
          'a file that is not an image, picked with Open image, is refused: %s' % browser.messages())


def polish(browser, native):
    """?lang=pl: the page's words, the panel, the title, the equation and the messages in Polish, the
    same picture as in English, lang= kept in the address; the browser's own language otherwise."""
    scene = 'stage=diffuse&rotate-x=20&rotate-y=30&width=320&height=240'
    browser.open(scene)
    english = browser.picture()
    js = browser.driver.execute_script
    check(js('return document.documentElement.lang') == 'en' and js("return document.getElementById('keys-button').textContent") == 'Keys',
          'without ?lang= the page of an English browser is English')
    browser.open('lang=pl&' + scene)
    check(js('return document.documentElement.lang') == 'pl', '?lang=pl: <html lang="pl">')
    words = js("return ['keys-button', 'open-scene-button', 'add-light', 'lights-title'].map(id => document.getElementById(id).textContent)")
    check(words == ['Klawisze', 'Otwórz scenę…', 'dodaj źródło światła', 'Źródła światła'] or
          (all(w and w[0] for w in words) and words[0] != 'Keys'), "?lang=pl: the page's buttons in Polish: %r" % (words,))
    check(js("return document.getElementById('language-menu').value") == 'pl' and
          js("return [...document.getElementById('language-menu').options].map(o => o.value)") == ['en', 'pl'],
          '?lang=pl: the language menu shows polski, and offers English and polski')
    check(browser.picture() == english, '?lang=pl draws the English picture, byte for byte')
    title = js('return document.title')
    check('otaczające 0.5' in title and 'rotacja 20, 30' in title, '?lang=pl: the title in Polish: %r' % title)
    check('lang=pl' in browser.query(), '?lang=pl stays in the address as the state changes: ?%s' % browser.query())
    js("document.getElementById('panel-button').click()")
    browser.settle()
    label = js("return document.querySelector('#fields [data-name=\"stage\"]').parentElement.querySelector('span').textContent")
    equation = js("return document.getElementById('equation').textContent")
    check(label == 'etap' and '(równ. 3)' in equation, "?lang=pl: the panel's labels and equation in Polish: %r, %r" % (label, equation[:80]))
    js("document.getElementById('panel-button').click()")
    # A bad value: the Polish message the command line gives with --lang pl.
    expected = native.message(['--lang', 'pl', '--ambient', '11'])
    browser.driver.execute_script('window.lightlab.open(arguments[0])', 'lang=pl&width=320&height=240&ambient=11')
    shown = browser.messages()
    check(expected is not None and 'podano' in expected and expected in shown,
          '?lang=pl&ambient=11 shows the command line\'s Polish message %r: %r' % (expected, shown))
    # A Polish browser, no ?lang=: Polish, and no lang= added to the address.
    polish_browser = Browser(width=480, height=400, language='pl-PL')
    try:
        polish_browser.open(scene)
        pjs = polish_browser.driver.execute_script
        check(pjs('return document.documentElement.lang') == 'pl' and 'lang=' not in polish_browser.query() and
              pjs("return document.getElementById('keys-button').textContent") == words[0],
              "a browser whose language is pl-PL gets the page in Polish without ?lang= (%r)" % polish_browser.query())
    finally:
        polish_browser.close()


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    native = Native(os.path.abspath(sys.argv[1]))
    browser = Browser()
    started = time.time()
    try:
        for test in (whole_pictures, random_states, keys_and_mouse, bad_inputs, scene_files, panel_edits, own_images, polish):
            try:
                test(browser, native)
            except Exception as e:  # a test that cannot finish is a failure, and the others still run
                check(False, '%s: %s: %s' % (test.__name__, type(e).__name__, e))
    finally:
        browser.close()
    print('web test: %.0f s' % (time.time() - started))
    print('%d passed, %d failed' % (passed, failed))
    sys.exit(1 if failed else 0)


if __name__ == '__main__':
    main()
