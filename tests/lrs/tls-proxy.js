// The tests' LRS behind TLS (issue 37): an HTTPS server with the certificate and key the test
// made (its own certificate authority), passing every request on to the plain LRS and its answer
// back. Usage: node tls-proxy.js PORT CERT.pem KEY.pem UPSTREAM_PORT
const https = require('https');
const http = require('http');
const fs = require('fs');
const [port, cert, key, upstream] = process.argv.slice(2);
https.createServer({cert: fs.readFileSync(cert), key: fs.readFileSync(key)}, (req, res) => {
  const out = http.request({host: '127.0.0.1', port: Number(upstream), method: req.method,
                            path: req.url, headers: req.headers}, (answer) => {
    res.writeHead(answer.statusCode, answer.headers);
    answer.pipe(res);
  });
  out.on('error', (e) => { res.writeHead(502); res.end(String(e)); });
  req.pipe(out);
}).listen(Number(port), '127.0.0.1', () => console.log(`tls proxy on ${port}`));
