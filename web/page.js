// lightlab's web page: the canvas, the keys and the mouse, the panel, the address. The state, the
// parameter table, the messages and the pictures are the C++ program's (web/main.cpp, the same
// core and renderer as the native lightlab); this script only moves events and text between the
// page and it.
'use strict';

window.lightlabFrames = 0;  // one more after each frame drawn (tests wait on it)

const canvas = document.getElementById('canvas');
const $ = (id) => document.getElementById(id);

var Module = {
  canvas,
  onRuntimeInitialized: start,
  print: (text) => console.log(text),
  printErr: (text) => console.warn(text),
};

let ll = null;           // the program's functions
let dirty = true;        // a frame to draw
let fixedSize = false;   // width and height came with the address: the canvas keeps them

function start() {
  const f = (name, result, args) => Module.cwrap(name, result, args);
  ll = {
    init: f('ll_init', 'string', []),
    load: f('ll_load', 'string', ['string']),
    resize: f('ll_resize', null, ['number', 'number']),
    draw: f('ll_draw', 'number', ['number']),
    key: f('ll_key', 'string', ['string', 'number', 'number']),
    drag: f('ll_drag', 'number', ['number', 'number', 'number', 'number']),
    wheel: f('ll_wheel', 'number', ['number']),
    click: f('ll_click', 'string', ['number', 'number']),
    probe: f('ll_probe', 'string', []),
    query: f('ll_query', 'string', []),
    title: f('ll_title', 'string', []),
    width: f('ll_width', 'number', []),
    height: f('ll_height', 'number', []),
    parameters: f('ll_parameters', 'string', []),
    set: f('ll_set', 'string', ['string', 'string']),
    setLights: f('ll_set_lights', 'string', ['string']),
    scene: f('ll_scene', 'string', []),
    loadScene: f('ll_load_scene', 'string', ['string', 'string']),
    loadPattern: f('ll_load_pattern', 'string', ['string', 'string']),
    loadImageAt: f('ll_load_image', 'string', ['string', 'string', 'number', 'number']),
    benchmark: f('ll_benchmark', 'number', ['number']),
    equation: f('ll_equation', 'string', []),
    keys: f('ll_keys', 'string', []),
    setLanguage: f('ll_set_language', 'string', ['string']),
    languages: f('ll_languages', 'string', []),
    translate: f('ll_translate', 'string', ['string', 'string']),
  };
  chooseLanguage();
  const problem = ll.init();
  if (problem) {
    showMessages([problem]);
    return;
  }
  // The window's list, where the page does otherwise said so, and the page's own key.
  const here = { 'Esc': tr('nothing here (close the tab to leave)'), 'Shift+F12': tr('as F12 (the panel is the page\'s, not the picture\'s)'),
                 'F12': tr('download the picture as render writes it (PNG)'), 'Ctrl+S': tr('download the scene file') };
  for (const [keys, does] of [...JSON.parse(ll.keys()), ['U / Ctrl+L', tr('copy the address of this picture')]]) {
    const row = $('key-table').insertRow();
    row.insertCell().textContent = keys;
    row.insertCell().textContent = here[keys] || does;
  }
  loadAddress(location.search);
  connect();
  requestAnimationFrame(frame);
  // For tests and the benchmark: the picture as the PNG download has it, a state loaded as a new
  // address would load it, the frame time.
  window.lightlab = {
    ready: true,
    picturePNG,
    open: (search) => { history.replaceState(null, '', '?' + search); loadAddress(search); },
    benchmark: (frames) => ll.benchmark(frames),
    // The panel's edits, as its widgets make them (for the tests): set(name, value), setLights(specs).
    set: (name, value) => set(name, value),
    setLights: (specs) => setLights(specs),
  };
}

// ---- the state -------------------------------------------------------------------------------

// ---- the language ----------------------------------------------------------------------------

// The page's language: the address's ?lang=, else the first of the browser's languages that
// lightlab speaks, else English; lang= stays in the address only where the address or the menu
// gave it. The messages, the panel and the page's own words follow it.
let addressLanguage = '';
const LANGUAGE_NAMES = { en: 'English', pl: 'polski' };

function tr(message) { return ll.translate('', message); }
function trc(context, message) { return ll.translate(context, message); }

function chooseLanguage() {
  const speaks = ll.languages().split(',');
  addressLanguage = new URLSearchParams(location.search).get('lang') || '';
  const wanted = addressLanguage ? [addressLanguage] : [...(navigator.languages || []), navigator.language || ''];
  let language = 'en';
  for (const code of wanted) {
    const base = (code || '').toLowerCase().split(/[-_]/)[0];
    if (speaks.includes(base)) {
      language = base;
      break;
    }
  }
  ll.setLanguage(language);
  document.documentElement.lang = language;
  const menu = $('language-menu');
  menu.replaceChildren(...speaks.map((code) => new Option(LANGUAGE_NAMES[code] || code, code, false, code === language)));
  menu.title = tr('the language of the page and its messages');
  menu.onchange = () => {
    const params = new URLSearchParams(location.search);
    params.set('lang', menu.value);
    location.search = params.toString();  // the page again, in that language
  };
  // The page's own words (index.html holds only the ids).
  const words = {
    'panel-button': [tr('Panel'), tr('the parameter panel (Tab)')],
    'link-button': [tr('Link'), tr('copy the address of this picture (U or Ctrl+L)')],
    'png-button': [tr('PNG'), tr('download the picture as a PNG (F12)')],
    'scene-button': [tr('Scene'), tr('download the scene file (Ctrl+S)')],
    'open-scene-button': [tr('Open scene…'), tr('load a scene file (.toml)')],
    'open-pattern-button': [tr('Open pattern…'), tr('put a pattern file (.toml) on the pisanka')],
    'open-image-button': [tr('Open image…'), tr('an image (PNG or JPEG) as the diffuse map; or drop one on the picture')],
    'keys-button': [tr('Keys'), tr('every key and mouse action (H)')],
    'add-light': [tr('add a light'), ''],
    'lights-title': [tr('Lights'), ''],
  };
  for (const [id, [text, title]] of Object.entries(words)) {
    $(id).textContent = text;
    if (title) $(id).title = title;
  }
  canvas.setAttribute('aria-label', tr('the scene: arrows rotate, F1 and F2 change the ambient light, H lists every key'));
  $('panel').setAttribute('aria-label', tr('parameters'));
}

// The address without lang=, which is the page's and not the scene's.
function sceneSearch(search) {
  const params = new URLSearchParams(search);
  params.delete('lang');
  return params.toString();
}

function withLanguage(query) {
  return addressLanguage ? query + (query ? '&' : '') + 'lang=' + encodeURIComponent(addressLanguage) : query;
}

function loadAddress(search) {
  search = sceneSearch(search);
  const params = new URLSearchParams(search);
  fixedSize = params.has('width') || params.has('height');
  const errors = JSON.parse(ll.load(search));
  showMessages(errors.map(([, message]) => message));
  $('probe').hidden = true;
  sizeCanvas();
  changed();
}

function sizeCanvas() {
  let w, h;
  if (fixedSize) {
    w = ll.width();
    h = ll.height();
  } else {
    w = Math.max(16, window.innerWidth);
    h = Math.max(16, window.innerHeight);
    ll.resize(w, h);
  }
  // One canvas pixel a CSS pixel: the picture is the one `lightlab render` draws at this size.
  canvas.width = w;
  canvas.height = h;
  canvas.style.width = w + 'px';
  canvas.style.height = h + 'px';
  document.body.classList.toggle('fixed', fixedSize);  // a picture of its own size, centred
}

// The state changed: draw it, and say it in the address and the title.
function changed() {
  dirty = true;
  let query = ll.query();
  if (!fixedSize) query = query.replace(/&width=\d+&height=\d+$/, '');  // the canvas follows the window
  history.replaceState(null, '', '?' + withLanguage(query));
  document.title = ll.title();
  if (!$('panel').hidden) refreshPanel();
}

function frame() {
  if (dirty) {
    dirty = false;
    if (ll.draw(1)) showProbe(ll.probe());
    if (window.lightlabFrames === 0) window.lightlabFirstFrame = performance.now();  // since navigation
    window.lightlabFrames += 1;
  }
  requestAnimationFrame(frame);
}

// The picture alone (what `lightlab render` writes), without the lines over it, as a PNG data URL.
function picturePNG() {
  ll.draw(0);
  const url = canvas.toDataURL('image/png');
  dirty = true;  // the lines again at the next frame
  return url;
}

function showMessages(messages) {
  const box = $('messages');
  box.replaceChildren(...messages.map((m) => {
    const line = document.createElement('div');
    line.textContent = m;
    return line;
  }));
  clearTimeout(showMessages.timer);
  if (messages.length) showMessages.timer = setTimeout(() => box.replaceChildren(), 12000);
}

function showProbe(text) {
  $('probe').textContent = text;
  $('probe').hidden = text === '';
}

function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

function downloadPicture() {
  fetch(picturePNG()).then((r) => r.blob()).then((blob) => download('lightlab.png', blob));
}

function downloadScene() {
  download('lightlab-scene.toml', new Blob([ll.scene()], { type: 'application/toml' }));
}

function copyLink() {
  const address = location.origin + location.pathname + '?' + withLanguage(ll.query());  // with the picture's size
  const done = () => showMessages([tr('copied: %s').replace('%s', address)]);
  if (navigator.clipboard && window.isSecureContext) {
    navigator.clipboard.writeText(address).then(done, () => prompt(tr('the address of this picture'), address));
  } else {
    prompt(tr('the address of this picture'), address);
  }
}

// ---- keys and mouse --------------------------------------------------------------------------

function pageAction(action) {
  switch (action) {
    case 'changed': changed(); break;
    case 'panel': togglePanel(); break;
    case 'help': $('keys').hidden = !$('keys').hidden; break;
    case 'fullscreen':
      if (document.fullscreenElement) document.exitFullscreen();
      else document.documentElement.requestFullscreen();
      break;
    case 'save-scene': downloadScene(); break;
    case 'screenshot': case 'screenshot-window': downloadPicture(); break;
    case 'quit': showMessages([tr('Esc closes the native window; close the tab to leave the page')]); break;
  }
}

function connect() {
  document.addEventListener('keydown', (e) => {
    if (e.target.closest && e.target.closest('#panel') && e.code !== 'Tab') return;  // typed into a field
    if ((e.ctrlKey && e.code === 'KeyL') || (e.code === 'KeyU' && !e.ctrlKey && !e.altKey && !e.metaKey)) {
      e.preventDefault();
      copyLink();
      return;
    }
    const action = ll.key(e.code, e.shiftKey ? 1 : 0, e.ctrlKey ? 1 : 0);
    if (action === 'unknown') return;  // the browser's key
    e.preventDefault();
    pageAction(action);
  });

  let drag = null;
  canvas.addEventListener('pointerdown', (e) => {
    canvas.focus();
    if (e.button === 0 && e.ctrlKey) {  // the probe where the ray meets the object; none on the background
      showProbe(ll.click(e.offsetX, e.offsetY));
      if ($('probe').textContent) console.log($('probe').textContent);
      dirty = true;
      return;
    }
    if (e.button !== 0 && e.button !== 2) return;
    drag = { button: e.button, shift: e.shiftKey, x: e.clientX, y: e.clientY };
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    if (ll.drag(drag.button, drag.shift ? 1 : 0, dx, dy)) changed();
  });
  const release = () => { drag = null; };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    if (e.deltaY !== 0 && ll.wheel(e.deltaY < 0 ? 1 : -1)) changed();
  }, { passive: false });
  window.addEventListener('resize', () => {
    if (!fixedSize) {
      sizeCanvas();
      changed();
    }
  });
  window.addEventListener('popstate', () => loadAddress(location.search));

  $('panel-button').onclick = togglePanel;
  $('link-button').onclick = copyLink;
  $('png-button').onclick = downloadPicture;
  $('scene-button').onclick = downloadScene;
  $('keys-button').onclick = () => { $('keys').hidden = !$('keys').hidden; };
  $('open-scene-button').onclick = () => $('scene-file').click();
  $('open-pattern-button').onclick = () => $('pattern-file').click();
  $('scene-file').onchange = (e) => readPicked(e.target, (name, text) => {
    const message = ll.loadScene(name, text);
    if (message) return showMessages([message]);
    fixedSize = true;  // the scene's picture, at its size
    sizeCanvas();
    showMessages([]);
    changed();
  });
  $('pattern-file').onchange = (e) => readPicked(e.target, (name, text) => {
    const message = ll.loadPattern(name, text);
    showMessages(message ? [message] : []);
    if (!message) changed();
  });
  $('add-light').onclick = () => setLights([...lightSpecs(), JSON.parse(ll.parameters()).newLight]);
  // An image of one's own as the diffuse map: picked, or dropped on the picture. It stays in the
  // page (the address cannot carry it).
  $('open-image-button').onclick = () => $('image-file').click();
  $('image-file').onchange = (e) => {
    const file = e.target.files[0];
    e.target.value = '';
    if (file) useImage(file);
  };
  $('canvas').addEventListener('dragover', (e) => e.preventDefault());
  $('canvas').addEventListener('drop', (e) => {
    e.preventDefault();
    const file = e.dataTransfer.files[0];
    if (file) useImage(file);
  });
}

function useImage(file) {
  if (file.size > (256 << 20)) return showMessages([tr('%s: larger than 256 MiB, not an image lightlab takes').replace('%s', file.name)]);
  file.arrayBuffer().then((buffer) => {
    const bytes = new Uint8Array(buffer);
    const at = Module._malloc(Math.max(1, bytes.length));
    Module.HEAPU8.set(bytes, at);
    const message = ll.loadImageAt('texture', file.name, at, bytes.length);
    Module._free(at);
    showMessages(message ? [message] : []);
    if (!message) changed();
  });
}

function readPicked(input, use) {
  const file = input.files[0];
  input.value = '';
  if (!file) return;
  if (file.size > (1 << 20)) return showMessages([tr('%s: larger than 1 MiB, not a lightlab file').replace('%s', file.name)]);
  file.text().then((text) => use(file.name, text));
}

// ---- the panel: generated from the parameter table -------------------------------------------

function togglePanel() {
  $('panel').hidden = !$('panel').hidden;
  if (!$('panel').hidden) buildPanel();
  canvas.focus();
}

let table = null;  // ll.parameters() as the panel was built

function set(name, value, field) {
  const message = ll.set(name, value);
  if (field) field.classList.toggle('bad', message !== '');
  showMessages(message ? [message] : []);
  if (!message) {
    if (name === 'width' || name === 'height') {
      fixedSize = true;
      sizeCanvas();
    }
    changed();
  }
}

function control(p) {
  const value = p.value === null ? '' : p.value;
  let field;
  if (p.type === 'flag') {
    field = document.createElement('input');
    field.type = 'checkbox';
    field.checked = value === 'true';
    field.onchange = () => set(p.name, field.checked ? '1' : '0', field);
  } else if (p.type === 'choice' || p.type === 'path') {
    field = document.createElement('select');
    for (const c of p.choices) field.add(new Option(c, c));
    if (p.type === 'path' && value && !p.choices.includes(value)) field.add(new Option(value, value));
    if (value === '') field.add(new Option(tr('the stage\'s'), ''));
    field.value = value;
    field.onchange = () => set(p.name, field.value, field);
  } else if (p.type === 'number' || p.type === 'integer') {
    field = document.createElement('div');
    field.className = 'range';
    const slider = document.createElement('input'), box = document.createElement('input');
    slider.type = 'range';
    slider.min = p.lo;
    slider.max = p.hi;
    slider.step = p.type === 'integer' ? 1 : (p.hi - p.lo) / 1000;
    box.type = 'text';
    box.placeholder = tr('the stage\'s');
    slider.value = box.value = value;
    slider.oninput = () => { box.value = slider.value; set(p.name, slider.value, box); };
    box.onchange = () => { slider.value = box.value; set(p.name, box.value, box); };
    field.append(slider, box);
    field.update = (v) => { if (document.activeElement !== box) box.value = slider.value = v; };
  } else {  // triple, pair, list: as the command line writes them
    field = document.createElement('input');
    field.type = 'text';
    field.placeholder = p.value === null ? tr('the stage\'s') : p.valueName;
    field.value = value;
    field.onchange = () => set(p.name, field.value, field);
  }
  if (!field.update) {
    field.update = (v) => {
      if (document.activeElement === field) return;
      if (field.type === 'checkbox') {
        field.checked = v === 'true';
        return;
      }
      if (field.tagName === 'SELECT' && ![...field.options].some((o) => o.value === v))
        field.add(new Option(v === '' ? tr('the stage\'s') : v, v));  // a pattern file, or left to the stage
      field.value = v;
    };
  }
  field.title = '--' + p.name + ': ' + p.help + (p.allowed ? ' (' + p.allowed + ')' : '');
  return field;
}

function buildPanel() {
  table = JSON.parse(ll.parameters());
  const byName = new Map(table.parameters.map((p) => [p.name, p]));
  const fields = $('fields');
  fields.replaceChildren();
  const shown = new Set();
  const groups = [...table.groups, { title: tr('More'), names: table.parameters.map((p) => p.name) }];
  for (const g of groups) {
    const names = g.names.filter((n) => byName.has(n) && !shown.has(n));
    if (!names.length) continue;
    const h = document.createElement('h2');
    h.textContent = g.title;
    fields.append(h);
    for (const name of names) {
      shown.add(name);
      const p = byName.get(name);
      const label = document.createElement('label');
      const text = document.createElement('span');
      text.textContent = ll.translate('parameter', name);  // the panel's label, as the window's
      const field = control(p);
      field.dataset.name = name;
      label.append(text, field);
      fields.append(label);
    }
  }
  refreshPanel();
}

function lightSpecs() {
  return [...document.querySelectorAll('#light-list input')].map((i) => i.value);
}

function setLights(specs) {
  const message = ll.setLights(specs.join('\n'));
  showMessages(message ? [message] : []);
  if (!message) changed();
  refreshPanel();
}

function refreshPanel() {
  const now = JSON.parse(ll.parameters());
  for (const p of now.parameters) {
    const field = document.querySelector('#fields [data-name="' + p.name + '"]');
    if (field) field.update(p.value === null ? '' : p.value);
  }
  $('equation').textContent = ll.equation();
  const list = $('light-list');
  if (document.activeElement && list.contains(document.activeElement)) return;
  list.replaceChildren(...now.lights.map((spec, i) => {
    const row = document.createElement('div');
    row.className = 'light';
    const input = document.createElement('input');
    input.type = 'text';
    input.value = spec;
    input.title = tr('light %s: type, color, ambient, position, direction, attenuation, angles (KEY:VALUE joined by ;)').replace('%s', i);
    input.onchange = () => setLights(lightSpecs());
    const remove = document.createElement('button');
    remove.textContent = tr('remove');
    remove.disabled = now.lights.length === 1;
    remove.onclick = () => setLights(now.lights.filter((_, j) => j !== i));
    row.append(input, remove);
    return row;
  }));
  $('add-light').disabled = now.lights.length >= 8;
}
