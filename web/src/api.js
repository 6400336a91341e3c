// The studio's JSON API (see include/mortar/studio/studio.hpp). Every call resolves to
// {ok: true, data} or {ok: false, error: {type, message}}; it never throws.
// A studio open beyond loopback prints its address with ?token=…; every API call carries it.
const token = new URLSearchParams(window.location.search).get('token');

async function call(method, path, body) {
  try {
    const headers = body === undefined ? {} : { 'Content-Type': 'application/json' };
    if (token) headers['X-Mortar-Token'] = token;
    const res = await fetch(path, {
      method,
      headers,
      body: body === undefined ? undefined : JSON.stringify(body),
    });
    const text = await res.text();
    const bytes = Number(res.headers.get('Content-Length')) || text.length;
    let data = null;
    try { data = text ? JSON.parse(text) : null; } catch (_) { data = null; }
    if (!res.ok) {
      const error = (data && data.error) || { type: 'http_' + res.status, message: `The studio answered ${res.status}.` };
      return { ok: false, status: res.status, error };
    }
    return { ok: true, status: res.status, data, bytes };
  } catch (e) {
    return { ok: false, status: 0, error: { type: 'network', message: 'The studio server did not answer (is `mortar studio` still running?).' } };
  }
}

// A file from the studio: {ok, blob, name} or {ok: false, error}.
async function download(path) {
  try {
    const headers = token ? { 'X-Mortar-Token': token } : {};
    const res = await fetch(path, { headers });
    if (!res.ok) {
      let error = null;
      try { error = (await res.json()).error; } catch (_) { error = null; }
      return { ok: false, status: res.status, error: error || { type: 'http_' + res.status, message: `The studio answered ${res.status}.` } };
    }
    const m = /filename="([^"]+)"/.exec(res.headers.get('Content-Disposition') || '');
    return { ok: true, status: res.status, blob: await res.blob(), name: m ? m[1] : 'program' };
  } catch (e) {
    return { ok: false, status: 0, error: { type: 'network', message: 'The studio server did not answer (is `mortar studio` still running?).' } };
  }
}

export const api = {
  preflight: (id, format) => call('GET', `/api/sessions/${id}/preflight?format=${encodeURIComponent(format)}`),
  exportProgram: (id, format) => download(`/api/sessions/${id}/export?format=${encodeURIComponent(format)}`),
  scene: () => call('GET', '/api/scene'),
  robot: (id) => call('GET', id ? `/api/sessions/${id}/robot` : '/api/robot'),
  meshes: (id) => call('GET', `/api/sessions/${id}/meshes`),
  sessions: () => call('GET', '/api/sessions'),
  create: () => call('POST', '/api/sessions', {}),
  open: (id) => call('GET', `/api/sessions/${id}`),
  say: (id, text) => call('POST', `/api/sessions/${id}/say`, { text }),
  undo: (id) => call('POST', `/api/sessions/${id}/undo`, {}),
  approve: (id) => call('POST', `/api/sessions/${id}/approve`, {}),
};
