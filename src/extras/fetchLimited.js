// fetch() for the loaders: errors that name the URL, abort through an AbortSignal at every
// step, and a body read as a stream that stops at a size limit.

/** The error a signal was aborted with (its reason, normally a DOMException named AbortError). */
export function abortReason(signal) {
  if (signal.reason !== undefined) return signal.reason;
  return new DOMException('The operation was aborted.', 'AbortError');
}

/** `promise`, or the signal's reason as soon as the signal aborts (the work itself goes on). */
export function abortable(promise, signal) {
  if (!signal) return promise;
  return new Promise((resolve, reject) => {
    const onAbort = () => reject(abortReason(signal));
    if (signal.aborted) return onAbort();
    signal.addEventListener('abort', onAbort, { once: true });
    promise.then(
      (value) => {
        signal.removeEventListener('abort', onAbort);
        resolve(value);
      },
      (err) => {
        signal.removeEventListener('abort', onAbort);
        reject(err);
      },
    );
  });
}

/** Stops a body we will not read, without letting a rejection escape. */
function discard(response) {
  try {
    const p = response.body?.cancel();
    if (p) p.catch(() => {});
  } catch {
    // A locked or already consumed body: nothing to release.
  }
}

/** fetch() with errors that name the URL; an abort rejects with the signal's reason. */
export async function fetchChecked(fetchImpl, url, signal, ErrorClass) {
  signal?.throwIfAborted();
  let response;
  try {
    response = await fetchImpl(url, signal ? { signal } : {});
  } catch (err) {
    if (signal?.aborted) throw abortReason(signal);
    if (err instanceof Error && err.name === 'AbortError') throw err;
    const reason = err instanceof Error ? err.message : String(err);
    throw new ErrorClass(`${url}: network error: ${reason}`, { url, reason: 'network', cause: err });
  }
  if (signal?.aborted) {
    discard(response);
    throw abortReason(signal);
  }
  if (!response.ok) {
    discard(response);
    const text = response.statusText ? ` ${response.statusText}` : '';
    throw new ErrorClass(`${url}: HTTP ${response.status}${text}`, {
      url,
      reason: 'http',
      expected: 'HTTP 200',
    });
  }
  return response;
}

/**
 * Reads a body as bytes, stopping as soon as it exceeds `maxBytes` or the signal aborts;
 * failures are `ErrorClass` errors that name the URL.
 * @param {Response} response
 * @param {string} url
 * @param {number} maxBytes
 * @param {AbortSignal | undefined} signal
 * @param {any} ErrorClass
 * @returns {Promise<Uint8Array>}
 */
export async function readBytesLimited(response, url, maxBytes, signal, ErrorClass) {
  const tooBig = (bytes, how) =>
    new ErrorClass(
      `${url}: the file is ${how} ${bytes} bytes, over the limit of ${maxBytes} bytes (option maxBytes)`,
      { url, expected: `at most ${maxBytes} bytes` },
    );
  const declared = response.headers?.get('content-length');
  if (declared !== null && declared !== undefined && declared !== '' && Number(declared) > maxBytes) {
    discard(response);
    throw tooBig(Number(declared), 'declared (Content-Length) as');
  }
  const body = response.body;
  if (!body) return new Uint8Array(0);

  const reader = body.getReader();
  const parts = [];
  let total = 0;
  const onAbort = () => {
    reader.cancel(abortReason(signal)).catch(() => {});
  };
  signal?.addEventListener('abort', onAbort, { once: true });
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (signal?.aborted) throw abortReason(signal);
      if (done) break;
      total += value.byteLength;
      if (total > maxBytes) {
        reader.cancel().catch(() => {});
        throw tooBig(total, 'at least');
      }
      parts.push(value);
    }
  } catch (err) {
    if (signal?.aborted) throw abortReason(signal);
    if (err instanceof ErrorClass) throw err;
    const reason = err instanceof Error ? err.message : String(err);
    throw new ErrorClass(`${url}: reading the response failed: ${reason}`, { url, cause: err });
  } finally {
    signal?.removeEventListener('abort', onAbort);
    try {
      reader.releaseLock();
    } catch {
      // Already released after cancel.
    }
  }
  if (parts.length === 1) return parts[0];
  const bytes = new Uint8Array(total);
  let offset = 0;
  for (const part of parts) {
    bytes.set(part, offset);
    offset += part.byteLength;
  }
  return bytes;
}

/**
 * Reads a body as UTF-8 text (the JSON of a model file), stopping as soon as it exceeds
 * `maxBytes` or the signal aborts; failures are `ErrorClass` errors that name the URL.
 */
export async function readTextLimited(response, url, maxBytes, signal, ErrorClass) {
  const bytes = await readBytesLimited(response, url, maxBytes, signal, ErrorClass);
  try {
    // fatal: invalid UTF-8 is an error rather than silent U+FFFD; the BOM is stripped.
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch (err) {
    throw new ErrorClass(`${url}: the file is not valid UTF-8 text (expected JSON)`, {
      url,
      expected: 'UTF-8 JSON text',
      cause: err,
    });
  }
}
