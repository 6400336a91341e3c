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
    let data = null;
    try { data = text ? JSON.parse(text) : null; } catch (_) { data = null; }
    if (!res.ok) {
      const error = (data && data.error) || { type: 'http_' + res.status, message: `The studio answered ${res.status}.` };
      return { ok: false, status: res.status, error };
    }
    return { ok: true, status: res.status, data };
  } catch (e) {
    return { ok: false, status: 0, error: { type: 'network', message: 'The studio server did not answer (is `mortar studio` still running?).' } };
  }
}

export const api = {
  scene: () => call('GET', '/api/scene'),
  robot: (id) => call('GET', id ? `/api/sessions/${id}/robot` : '/api/robot'),
  sessions: () => call('GET', '/api/sessions'),
  create: () => call('POST', '/api/sessions', {}),
  open: (id) => call('GET', `/api/sessions/${id}`),
  say: (id, text) => call('POST', `/api/sessions/${id}/say`, { text }),
  undo: (id) => call('POST', `/api/sessions/${id}/undo`, {}),
  approve: (id) => call('POST', `/api/sessions/${id}/approve`, {}),
};
