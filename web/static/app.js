// chainsight's web app: identify a robot from phone photos (a scan, photo by photo), see it in
// 3D, browse the history, keep the inventory. It is a client of the public API and nothing
// more: every call below is one a curl user could make.
import { RobotViewer } from './viewer.js';

const $ = (id) => document.getElementById(id);
const KEY_STORE = 'chainsight-api-key';
// Overlays are fetched at most this large: a phone need not load a 12 MP PNG.
const OVERLAY_SIDE = 1600;

// ---- the API ---------------------------------------------------------------------------

// A problem+json answer (or a failure to reach the service), in words a person can read.
class ApiProblem extends Error {
  constructor({ status = 0, title, detail = '', type = '' }) {
    super(`${title}${detail ? `: ${detail}` : ''}`);
    Object.assign(this, { status, title, detail, type });
  }
}

// The key is kept in sessionStorage: it lives as long as the tab.
let apiKey = sessionStorage.getItem(KEY_STORE) || '';

async function problemOf(status, statusText, text) {
  let body = {};
  try { body = JSON.parse(text); } catch { /* not problem+json: keep the status line */ }
  const problem = new ApiProblem({
    status,
    title: body.title || statusText || `HTTP ${status}`,
    detail: body.detail || '',
    type: body.type || '',
  });
  if (status === 401) askForKey(problem.detail);
  if (status === 403) problem.detail += ' (this key\'s role may not do this; ask an admin for a key with the role it needs)';
  if (status === 429 || status === 503) problem.detail += ' Try again in a moment.';
  return problem;
}

async function api(path, { method = 'GET', json, as = 'json' } = {}) {
  const headers = new Headers();
  if (apiKey) headers.set('X-API-Key', apiKey);
  let body;
  if (json !== undefined) {
    headers.set('content-type', 'application/json');
    body = JSON.stringify(json);
  }
  let response;
  try {
    response = await fetch(path, { method, headers, body });
  } catch (error) {
    throw new ApiProblem({ title: 'The service cannot be reached', detail: error.message });
  }
  if (!response.ok) throw await problemOf(response.status, response.statusText, await response.text());
  if (as === 'blob') return response.blob();
  if (as === 'text') return response.text();
  return response.status === 204 ? null : response.json();
}

// A photo upload with progress (fetch cannot report upload progress; XMLHttpRequest can).
function upload(path, file, idempotencyKey, onProgress) {
  return new Promise((resolve, reject) => {
    const xhr = new XMLHttpRequest();
    xhr.open('POST', path);
    if (apiKey) xhr.setRequestHeader('X-API-Key', apiKey);
    xhr.setRequestHeader('content-type', photoType(file));
    xhr.setRequestHeader('Idempotency-Key', idempotencyKey);
    xhr.upload.onprogress = (e) => { if (e.lengthComputable) onProgress(e.loaded / e.total); };
    xhr.onload = async () => {
      if (xhr.status >= 200 && xhr.status < 300) resolve(JSON.parse(xhr.responseText));
      else reject(await problemOf(xhr.status, xhr.statusText, xhr.responseText));
    };
    xhr.onerror = () => reject(new ApiProblem({ title: 'The upload did not reach the service', detail: 'check the connection and send it again' }));
    xhr.send(file);
  });
}

function photoType(file) {
  if (file.type === 'image/jpeg' || file.type === 'image/png') return file.type;
  if (/\.png$/i.test(file.name)) return 'image/png';
  if (/\.jpe?g$/i.test(file.name)) return 'image/jpeg';
  // The service tells a JPEG from a PNG by its bytes, and names anything else (HEIC, say).
  return 'application/octet-stream';
}

// `crypto.randomUUID` needs a secure context, which a phone on the lab network is not.
function randomKey() {
  const bytes = crypto.getRandomValues(new Uint8Array(16));
  return Array.from(bytes, (b) => b.toString(16).padStart(2, '0')).join('');
}

// ---- page furniture ----------------------------------------------------------------------

function showProblem(error) {
  const problem = error instanceof ApiProblem ? error : new ApiProblem({ title: 'Something went wrong', detail: String(error?.message || error) });
  $('problem-title').textContent = problem.title;
  $('problem-detail').textContent = problem.detail;
  $('problem').hidden = false;
}

function clearProblem() {
  $('problem').hidden = true;
}

// Runs an action of the page: its problem, if any, is shown, never thrown.
async function attempt(action) {
  clearProblem();
  try {
    return await action();
  } catch (error) {
    showProblem(error);
    return undefined;
  }
}

function askForKey(detail) {
  const dialog = $('key-dialog');
  if (detail) dialog.querySelector('p').textContent = detail;
  if (!dialog.open) dialog.showModal();
}

function el(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (name === 'on') for (const [event, handler] of Object.entries(value)) node.addEventListener(event, handler);
    else if (value !== undefined && value !== null && value !== false) node.setAttribute(name, value === true ? '' : value);
  }
  node.append(...children.filter((c) => c !== undefined && c !== null));
  return node;
}

function degrees(radians) {
  return `${((radians * 180) / Math.PI).toFixed(2)}°`;
}

function when(iso) {
  return iso ? new Date(iso).toLocaleString() : '';
}

function setImage(img, blob) {
  if (img.src.startsWith('blob:')) URL.revokeObjectURL(img.src);
  img.src = URL.createObjectURL(blob);
}

function downloadLink(text, filename, label) {
  return el('a', { href: URL.createObjectURL(new Blob([text], { type: 'application/xml' })), download: filename, class: 'button' }, label);
}

const pages = ['identify', 'history', 'inventory', 'cameras'];
const loaders = {};

function route() {
  const page = pages.includes(location.hash.slice(1)) ? location.hash.slice(1) : 'identify';
  for (const name of pages) $(`page-${name}`).hidden = name !== page;
  for (const link of document.querySelectorAll('nav a')) link.classList.toggle('active', link.dataset.page === page);
  loaders[page]?.();
}

// ---- answers (shared by the identify page and the history) ---------------------------------

function describeAnswer(answer, target) {
  $(`${target}-status`).textContent = answer.status;
  $(`${target}-status`).dataset.status = answer.status;
  $(`${target}-chain`).textContent = answer.chain || '(no module placed)';
}

// What the photos leave open, in words.
function unresolvedItems(answer) {
  const items = [];
  if (answer.base?.rule && answer.base.rule !== 'default' && answer.base.rule !== 'requested') items.push(`Base: ${answer.base.serial} (${answer.base.rule})`);
  for (const end of answer.open_ends || []) items.push(`Open end: nothing seen beyond port ${end.port} of ${end.serial}`);
  for (const u of answer.unattached || []) items.push(`Not attached: ${u.serial}${u.reason ? ` (${u.reason})` : ''}`);
  for (const g of answer.gaps || []) items.push(`Probably a hidden module between ${g.between ? g.between.join(' and ') : JSON.stringify(g)}`);
  const e = answer.expectation;
  if (e && !e.met) {
    if (e.missing?.length) items.push(`Expected but not seen: ${e.missing.join(', ')}`);
    if (e.extra?.length) items.push(`Seen but not expected: ${e.extra.join(', ')}`);
  }
  for (const a of answer.alternatives || []) items.push(`Another reading fits as well: ${a.chain}${a.differs_in?.length ? ` (differs in ${a.differs_in.join(', ')})` : ''}`);
  for (const w of answer.warnings || []) items.push(w);
  return items;
}

function jointRows(answer) {
  return (answer.modules || []).filter((m) => m.joint_angle).map((m) => {
    const j = m.joint_angle;
    return el('tr', {},
      el('td', {}, `${m.serial} (${m.type})`),
      el('td', {}, degrees(j.value)),
      el('td', {}, j.sigma === null || j.sigma === undefined ? '' : degrees(j.sigma)),
      el('td', { class: j.determined ? 'ok' : 'open' }, j.determined ? 'determined' : 'undetermined'));
  });
}

// ---- identify: a scan, photo by photo --------------------------------------------------------

const identify = {
  scan: null,
  answers: [],
  file: null,
  idempotencyKey: null,
  identificationId: null,
  viewer: null,
};

function selectPhoto(file) {
  if (!file) return;
  identify.file = file;
  identify.idempotencyKey = randomKey();
  $('drop-text').textContent = `${file.name} (${Math.round(file.size / 1024)} KiB)`;
  setImage($('photo-preview'), file);
  $('photo-preview').hidden = false;
}

function scanOptions() {
  const options = { xacro: true };
  const fx = $('fx-input').value.trim();
  if (fx) options.fx = Number(fx);
  else if ($('camera-select').value) options.camera = $('camera-select').value;
  const base = $('base-input').value.trim();
  if (base) options.base = base;
  const expect = $('expect-input').value.trim();
  if (expect) options.expect = expect.replace(/\s+/g, '');
  return options;
}

function setScanControls() {
  const open = identify.scan && identify.scan.state === 'open';
  $('upload-button').textContent = open ? 'Add this photo' : 'Identify';
  $('new-scan-button').hidden = !identify.scan;
  $('close-scan-button').hidden = !open || identify.scan.photo_count === 0;
  for (const id of ['camera-select', 'fx-input', 'base-input', 'expect-input']) $(id).disabled = Boolean(identify.scan);
}

async function submitPhoto(event) {
  event.preventDefault();
  if (!identify.file) {
    showProblem(new ApiProblem({ title: 'No photo yet', detail: 'take or choose a photo of the robot first' }));
    return;
  }
  await attempt(async () => {
    if (!identify.scan || identify.scan.state !== 'open') {
      identify.scan = await api('/v1/scans', { method: 'POST', json: scanOptions() });
      identify.answers = [];
      identify.identificationId = null;
      $('progress-list').replaceChildren();
      setScanControls();
    }
    const progress = $('upload-progress');
    progress.hidden = false;
    progress.value = 0;
    $('upload-state').textContent = 'Uploading…';
    try {
      const scan = await upload(identify.scan.links.photos, identify.file, identify.idempotencyKey, (part) => {
        progress.value = part;
        if (part >= 1) $('upload-state').textContent = 'Identifying…';
      });
      identify.scan = scan;
    } finally {
      progress.hidden = true;
      $('upload-state').textContent = '';
    }
    const answer = identify.scan.result;
    identify.answers.push(answer);
    // The photo is in the scan now: the next one starts from an empty choice.
    identify.file = null;
    $('photo-input').value = '';
    $('photo-preview').hidden = true;
    $('drop-text').textContent = answer.status === 'complete' ? 'Done: nothing is left open' : 'Take the next photo as suggested';
    await showIdentifyAnswer(answer);
    setScanControls();
    $('upload-state').textContent = `Photo ${identify.scan.photo_count} added.`;
  });
}

async function showIdentifyAnswer(answer) {
  $('answer').hidden = false;
  describeAnswer(answer, 'answer');
  $('guidance').replaceChildren(...(answer.next_photo || []).map((n) => el('li', {}, el('strong', {}, `${n.serial}, ${n.side}: `), n.say)));
  $('unresolved').replaceChildren(...unresolvedItems(answer).map((t) => el('li', {}, t)));
  $('joints').tBodies[0].replaceChildren(...jointRows(answer));
  const n = identify.answers.length;
  $('progress-list').append(el('li', {}, el('span', { class: 'badge', 'data-status': answer.status }, answer.status), ' ', answer.chain || '(nothing placed)', ` — ${answer.modules?.length || 0} modules`));
  const last = identify.scan.photo_count - 1;
  $('overlay-caption').textContent = `Photo ${last + 1} of ${identify.scan.photo_count}, with what the service read in it`;
  setImage($('overlay'), await api(`/v1/scans/${identify.scan.id}/overlay.png?photo=${last}&max_side=${OVERLAY_SIDE}`, { as: 'blob' }));
  showModel(identify, 'viewer', 'joint-sliders', answer);
  const downloads = [];
  if (answer.urdf) downloads.push(downloadLink(answer.urdf, 'robot.urdf', 'Download URDF'));
  if (answer.xacro) downloads.push(downloadLink(answer.xacro, 'robot.urdf.xacro', 'Download Xacro'));
  $('downloads').replaceChildren(...downloads);
  window.chainsight.answer = answer;
  window.chainsight.photos = n;
}

function showModel(holder, viewerId, slidersId, answer) {
  const box = $(viewerId).parentElement;
  box.hidden = !answer.urdf;
  if (!answer.urdf) return;
  holder.viewer ??= new RobotViewer($(viewerId), $(slidersId));
  holder.viewer.show(answer.urdf, answer);
  window.chainsight.viewers[viewerId] = holder.viewer;
}

async function closeScan() {
  await attempt(async () => {
    identify.scan = await api(identify.scan.links.close, { method: 'POST' });
    identify.identificationId = identify.scan.identification_id;
    setScanControls();
    $('upload-state').textContent = 'Saved as an identification.';
    $('downloads').append(el('a', { href: `#history`, class: 'button', on: { click: () => { records.pendingOpen = identify.identificationId; } } }, 'Open it in the history'));
  });
}

function startOver() {
  identify.scan = null;
  identify.answers = [];
  $('answer').hidden = true;
  $('upload-state').textContent = '';
  $('drop-text').textContent = 'Take a photo, or drop one here';
  setScanControls();
}

async function loadCameraChoices() {
  const select = $('camera-select');
  const chosen = select.value;
  await attempt(async () => {
    const { items } = await api('/v1/cameras');
    select.replaceChildren(el('option', { value: '' }, 'From the photo (EXIF)'), ...items.map((c) => el('option', { value: c.name }, `${c.name} (${c.width}×${c.height})`)));
    select.value = items.some((c) => c.name === chosen) ? chosen : '';
  });
}

// ---- history ----------------------------------------------------------------------------------

const records = { cursor: null, pendingOpen: null, viewer: null };

function historyQuery() {
  const query = new URLSearchParams({ limit: '20' });
  for (const [name, id] of [['status', 'history-status'], ['state', 'history-state'], ['serial', 'history-serial']]) {
    const value = $(id).value.trim();
    if (value) query.set(name, value);
  }
  const since = $('history-since').value;
  if (since) query.set('since', new Date(`${since}T00:00:00`).toISOString());
  return query;
}

async function loadHistory(more = false) {
  await attempt(async () => {
    const query = historyQuery();
    if (more && records.cursor) query.set('cursor', records.cursor);
    const page = await api(`/v1/identifications?${query}`);
    const rows = page.items.map((item) => el('tr', { class: 'clickable', on: { click: () => openIdentification(item.id) } },
      el('td', {}, when(item.created_at)),
      el('td', {}, el('span', { class: 'badge', 'data-status': item.status || item.state }, item.status || item.state)),
      el('td', { class: 'chain' }, item.chain || ''),
      el('td', { class: 'wide-only' }, String(item.serials?.length ?? ''))));
    const body = $('history-table').tBodies[0];
    if (more) body.append(...rows); else body.replaceChildren(...rows);
    records.cursor = page.next_cursor;
    $('history-more').hidden = !page.next_cursor;
  });
  if (records.pendingOpen) {
    const id = records.pendingOpen;
    records.pendingOpen = null;
    await openIdentification(id);
  }
}

async function openIdentification(id) {
  await attempt(async () => {
    const record = await api(`/v1/identifications/${id}`);
    $('history-detail').hidden = false;
    $('detail-id').textContent = id;
    $('detail-json').textContent = JSON.stringify(record, null, 2);
    const answer = record.result;
    if (!answer) {
      $('detail-status').textContent = record.state;
      $('detail-chain').textContent = record.problem ? `${record.problem.title}: ${record.problem.detail || ''}` : '';
      $('detail-viewer').parentElement.hidden = true;
      return;
    }
    describeAnswer(answer, 'detail');
    const count = record.photo?.count || 1;
    const showPhoto = async (k) => attempt(async () => setImage($('detail-overlay'), await api(`/v1/identifications/${id}/overlay.png?photo=${k}&max_side=${OVERLAY_SIDE}`, { as: 'blob' })));
    $('detail-photos').replaceChildren(...(count > 1 ? Array.from({ length: count }, (_, k) => el('button', { type: 'button', class: 'quiet', on: { click: () => showPhoto(k) } }, `Photo ${k + 1}`)) : []));
    await showPhoto(0);
    const urdf = answer.modules?.length ? await api(`/v1/identifications/${id}/urdf`, { as: 'text' }) : null;
    showModel(records, 'detail-viewer', 'detail-sliders', { ...answer, urdf });
    const links = [];
    if (urdf) {
      links.push(downloadLink(urdf, `${id}.urdf`, 'Download URDF'));
      const xacro = await api(`/v1/identifications/${id}/xacro`, { as: 'text' });
      links.push(downloadLink(xacro, `${id}.urdf.xacro`, 'Download Xacro'));
    }
    $('detail-downloads').replaceChildren(...links);
    $('history-detail').scrollIntoView({ behavior: 'smooth' });
  });
}

// ---- inventory ----------------------------------------------------------------------------------

const inventory = { cursor: null, editing: null, types: [] };

async function loadTypes() {
  const { items } = await api('/v1/module-types');
  inventory.types = items;
  $('types-table').tBodies[0].replaceChildren(...items.map((t) => el('tr', {},
    el('td', { class: 'mono' }, t.code), el('td', {}, t.name), el('td', {}, t.kind), el('td', {}, String(t.tag_slots?.length ?? 0)))));
  const options = () => items.map((t) => el('option', { value: t.code }, `${t.code} — ${t.name}`));
  const filter = $('filter-type').value;
  $('filter-type').replaceChildren(el('option', { value: '' }, 'any'), ...options());
  $('filter-type').value = filter;
  const chosen = $('module-type').value;
  $('module-type').replaceChildren(...options());
  if (chosen) $('module-type').value = chosen;
}

function tagsText(tags) {
  if (!tags.length) return '';
  return `${tags[0].family} ${tags.map((t) => t.tag_id).join(', ')}`;
}

async function loadModules(more = false) {
  const query = new URLSearchParams({ limit: '50' });
  if ($('filter-type').value) query.set('type', $('filter-type').value);
  if ($('filter-status').value) query.set('status', $('filter-status').value);
  if (more && inventory.cursor) query.set('cursor', inventory.cursor);
  const page = await api(`/v1/modules?${query}`);
  const rows = page.items.map((m) => el('tr', { 'data-serial': m.serial },
    el('td', {}, el('input', { type: 'checkbox', class: 'pick', value: m.serial, 'aria-label': `Select ${m.serial}` })),
    el('td', { class: 'mono' }, m.serial),
    el('td', {}, m.type),
    el('td', { class: 'wide-only' }, String(m.bus_id ?? '')),
    el('td', {}, m.status),
    el('td', { class: 'small wide-only' }, tagsText(m.tags)),
    el('td', { class: 'actions' },
      el('button', { type: 'button', class: 'quiet', on: { click: () => editModule(m) } }, 'Edit'),
      m.status === 'retired' ? null : el('button', { type: 'button', class: 'quiet', on: { click: () => retireModule(m) } }, 'Retire'))));
  const body = $('modules-table').tBodies[0];
  if (more) body.append(...rows); else body.replaceChildren(...rows);
  inventory.cursor = page.next_cursor;
  $('modules-more').hidden = !page.next_cursor;
}

function editModule(m) {
  inventory.editing = m;
  $('module-form-title').textContent = `Edit ${m.serial} (version ${m.version})`;
  $('module-tags').textContent = `Tags: ${m.tags.map((t) => `${t.family} ${t.tag_id} (${t.slot})`).join(', ')}`;
  $('module-tags').hidden = false;
  $('module-serial').value = m.serial;
  $('module-serial').disabled = true;
  $('module-type').value = m.type;
  $('module-type').disabled = true;
  $('module-bus').value = m.bus_id ?? '';
  $('module-status').value = m.status;
  $('module-notes').value = m.notes || '';
  $('module-save').textContent = 'Save';
  $('module-cancel').hidden = false;
  $('module-form').scrollIntoView({ behavior: 'smooth' });
}

function stopEditing() {
  inventory.editing = null;
  $('module-form').reset();
  $('module-form-title').textContent = 'Register a module';
  $('module-tags').hidden = true;
  $('module-serial').disabled = false;
  $('module-type').disabled = false;
  $('module-save').textContent = 'Register';
  $('module-cancel').hidden = true;
}

async function saveModule(event) {
  event.preventDefault();
  await attempt(async () => {
    const bus = $('module-bus').value.trim();
    const fields = { status: $('module-status').value, notes: $('module-notes').value };
    if (bus) fields.bus_id = Number(bus);
    if (inventory.editing) {
      const m = inventory.editing;
      // The version read with the module: a change made meanwhile by someone else is a 409/412.
      await api(`/v1/modules/${encodeURIComponent(m.serial)}`, { method: 'PATCH', json: { ...fields, bus_id: bus ? Number(bus) : null, version: m.version } });
    } else {
      await api('/v1/modules', { method: 'POST', json: { serial: $('module-serial').value.trim(), type: $('module-type').value, ...fields } });
    }
    // Only a saved module clears the form: a refused one keeps what was typed.
    stopEditing();
    await loadModules();
  });
}

async function retireModule(m) {
  await attempt(async () => {
    await api(`/v1/modules/${encodeURIComponent(m.serial)}/retire`, { method: 'POST' });
    await loadModules();
  });
}

async function labelSheet() {
  const serials = Array.from(document.querySelectorAll('#modules-table .pick:checked'), (c) => c.value);
  if (!serials.length) {
    showProblem(new ApiProblem({ title: 'No module selected', detail: 'tick the modules whose labels you want to print' }));
    return;
  }
  await attempt(async () => {
    setImage($('labels-image'), await api(`/v1/labels.svg?serials=${encodeURIComponent(serials.join(','))}`, { as: 'blob' }));
    $('labels').hidden = false;
  });
}

// ---- cameras ------------------------------------------------------------------------------------

async function loadCameras() {
  const { items } = await api('/v1/cameras');
  $('cameras-table').tBodies[0].replaceChildren(...items.map((c) => el('tr', {},
    el('td', { class: 'mono' }, c.name), el('td', {}, `${c.width}×${c.height}`), el('td', {}, String(c.fx)),
    el('td', { class: 'wide-only' }, String(c.fy)), el('td', { class: 'wide-only' }, `${c.cx}, ${c.cy}`))));
}

async function saveCamera(event) {
  event.preventDefault();
  await attempt(async () => {
    const number = (id) => ($(id).value.trim() === '' ? null : Number($(id).value));
    const width = number('camera-width');
    const height = number('camera-height');
    const fx = number('camera-fx');
    const profile = {
      name: $('camera-name').value.trim(), width, height, fx,
      fy: number('camera-fy') ?? fx,
      cx: number('camera-cx') ?? width / 2,
      cy: number('camera-cy') ?? height / 2,
    };
    await api('/v1/cameras', { method: 'POST', json: profile });
    $('camera-form').reset();
    await loadCameras();
  });
}

// ---- start --------------------------------------------------------------------------------------

// For the browser test and for anyone debugging in the console.
window.chainsight = { viewers: {}, answer: null, photos: 0 };

// Which key the page holds, as the service sees it (`GET /v1/access`, which is never a 401).
async function access() {
  const headers = apiKey ? { 'X-API-Key': apiKey } : {};
  const response = await fetch('/v1/access', { headers });
  if (!response.ok) throw await problemOf(response.status, response.statusText, await response.text());
  return response.json();
}

function showKey(state) {
  $('key-button').textContent = state.key ? `${state.key.name} (${state.key.role})` : state.keys_required ? 'API key needed' : 'Open (no keys yet)';
}

async function useKey(event) {
  event.preventDefault();
  const forget = event.submitter?.value === 'forget';
  apiKey = forget ? '' : $('key-input').value.trim();
  const state = await attempt(access);
  if (!state) return;
  if (apiKey && !state.key) {
    $('key-dialog').querySelector('p').textContent = 'The service does not know this key, or it was revoked. Check it and try again.';
    apiKey = '';
    return;
  }
  if (apiKey) sessionStorage.setItem(KEY_STORE, apiKey); else sessionStorage.removeItem(KEY_STORE);
  $('key-input').value = '';
  $('key-dialog').close();
  showKey(state);
  clearProblem();
  route();
}

async function start() {
  $('problem-close').addEventListener('click', clearProblem);
  $('key-button').addEventListener('click', () => askForKey());
  $('key-form').addEventListener('submit', useKey);
  $('photo-input').addEventListener('change', () => selectPhoto($('photo-input').files[0]));
  const drop = $('drop-zone');
  drop.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('over'); });
  drop.addEventListener('dragleave', () => drop.classList.remove('over'));
  drop.addEventListener('drop', (e) => {
    e.preventDefault();
    drop.classList.remove('over');
    selectPhoto(e.dataTransfer.files[0]);
  });
  $('identify-form').addEventListener('submit', submitPhoto);
  $('close-scan-button').addEventListener('click', closeScan);
  $('new-scan-button').addEventListener('click', startOver);

  $('history-form').addEventListener('submit', (e) => { e.preventDefault(); loadHistory(); });
  $('history-more').addEventListener('click', () => loadHistory(true));

  $('module-filter').addEventListener('submit', (e) => { e.preventDefault(); attempt(() => loadModules()); });
  $('modules-more').addEventListener('click', () => attempt(() => loadModules(true)));
  $('module-form').addEventListener('submit', saveModule);
  $('module-cancel').addEventListener('click', stopEditing);
  $('select-all').addEventListener('change', (e) => {
    for (const box of document.querySelectorAll('#modules-table .pick')) box.checked = e.target.checked;
  });
  $('labels-button').addEventListener('click', labelSheet);
  $('labels-print').addEventListener('click', () => window.print());
  $('camera-form').addEventListener('submit', saveCamera);

  loaders.identify = loadCameraChoices;
  loaders.history = () => loadHistory();
  loaders.inventory = () => attempt(async () => { await loadTypes(); await loadModules(); });
  loaders.cameras = () => attempt(loadCameras);
  window.addEventListener('hashchange', route);
  window.addEventListener('unhandledrejection', (e) => showProblem(e.reason));
  const state = await attempt(access);
  if (!state) return;
  showKey(state);
  if (state.keys_required && !state.key) {
    apiKey = '';
    sessionStorage.removeItem(KEY_STORE);
    askForKey('This service needs an API key. It is kept only while this tab is open. An admin makes one with `chainsight keys create --name NAME --role operator`.');
  } else {
    route();
  }
}

start();
